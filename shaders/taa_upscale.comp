#version 450 core
// The temporal upscaler (renderer/passes/TaaPass, RenderSettings::renderScale below 1): the
// frame is rendered at fewer pixels than the output, jittered, and each output pixel takes the
// one rendered sample nearest to it, weighted by a Gaussian of its distance (in output
// pixels), into its reprojected history, which keeps the summed weight of what it holds (alpha)
// up to uMaxWeight. Over the jitter cycle every output pixel sees samples near its centre: the
// output gets detail the rendered image lacks. The history is clipped as TAA clips it, to the
// rendered 3x3 neighbourhood's YCoCg mean +- two deviations; where it has none (the first frame,
// a disocclusion) the rendered image upsampled bilinearly stands in at a low weight, so real
// samples soon replace it. Lucent's own reconstruction in the spirit of AMD's FSR2, which is
// not in Debian; it is not FSR2.
layout(local_size_x = 8, local_size_y = 8) in;

#include "taa_common.glsl"

layout(binding = 1) uniform sampler2D uColor;   // this frame at the rendered size, linear HDR
layout(binding = 2) uniform sampler2D uHistory; // output size; rgb, a: summed sample weight
layout(binding = 3) uniform sampler2D uDepth;   // rendered size
layout(binding = 4) uniform sampler2D uVelocityNormal; // rendered size; xy: uv motion
layout(binding = 0, rgba16f) uniform writeonly image2D uResolved;

uniform ivec2 uSize;       // output
uniform ivec2 uInputSize;  // rendered
uniform vec2 uJitter;      // this frame's offset, in rendered pixels
uniform int uHasHistory;
uniform float uMaxWeight;
uniform float uHeldLimit; // uMaxWeight, or a frame's worth on a view's first still frame (TaaPass)
uniform int uStill; // as taa_resolve.comp: a still view's history is kept as it is, unweighted
uniform mat4 uReproject;   // see taa_resolve.comp

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    vec2 uv = (vec2(px) + 0.5) / vec2(uSize);
    // The jitter moves the image by +jitter, so rendered pixel i shows what lies at uv
    // (i + 0.5 - jitter) / inputSize of the unjittered view.
    vec2 at = uv * vec2(uInputSize) - 0.5 + uJitter;
    ivec2 nearestSample = clamp(ivec2(round(at)), ivec2(0), uInputSize - 1);
    vec2 offset = (at - vec2(nearestSample)) * vec2(uSize) / vec2(uInputSize); // output pixels
    // Moving: sigma of half an output pixel, a sample at the pixel's centre counts 1, one a pixel
    // away 0.14, so each frame fills most pixels. Still: the cycle's 16 / scale^2 offsets put
    // samples near every centre, and sigma a quarter pixel keeps the detail (bench quality,
    // built-in scene at 320x180: RMSE 0.125 at sigma 0.5, 0.116 at 0.35, 0.113 at 0.25 and
    // 0.2; native TAA 0.111. Since material textures take explicit gradients: 0.108, native TAA
    // 0.109, direct light 0.109).
    float weight = uStill != 0 ? exp(-8.0 * dot(offset, offset)) : exp(-2.0 * dot(offset, offset));
    vec3 current = finite(texelFetch(uColor, nearestSample, 0).rgb);

    vec3 m1 = vec3(0.0), m2 = vec3(0.0);
    float nearest = 2.0;
    ivec2 nearestPx = nearestSample;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = clamp(nearestSample + ivec2(x, y), ivec2(0), uInputSize - 1);
            vec3 c = toYCoCg(finite(texelFetch(uColor, q, 0).rgb));
            m1 += c;
            m2 += c * c;
            float d = texelFetch(uDepth, q, 0).r;
            if (d < nearest) {
                nearest = d;
                nearestPx = q;
            }
        }
    vec2 prevUv;
    if (nearest < 1.0) {
        prevUv = uv - texelFetch(uVelocityNormal, nearestPx, 0).xy;
    } else {
        vec4 prevClip = uReproject * vec4(uv * 2.0 - 1.0, 1.0, 1.0);
        prevUv = prevClip.w > 0.0 ? prevClip.xy / prevClip.w * 0.5 + 0.5 : vec2(-1.0);
    }
    if (uHasHistory == 0 || any(lessThan(prevUv, vec2(0.0))) || any(greaterThan(prevUv, vec2(1.0)))) {
        // No history: the rendered image upsampled, at a tenth of a centred sample's weight.
        imageStore(uResolved, px, vec4(finite(texture(uColor, uv).rgb), 0.1));
        return;
    }
    vec4 history = texture(uHistory, prevUv);
    vec3 mean = m1 / 9.0;
    vec3 sigma = sqrt(max(m2 / 9.0 - mean * mean, 0.0));
    vec3 h = toYCoCg(finite(history.rgb));
    // Twice TAA's box: each frame's 3x3 holds rendered samples at other places than the last
    // frame's, so detail finer than the rendered grid lies outside a box of one deviation and
    // would be clipped away (the built-in scene's checker floor: RMSE 0.029 at one deviation,
    // 0.023 at two, 0.0215 unclipped, against 4x4 supersampling at 320x180).
    vec3 units = abs((h - mean) / (2.0 * sigma + 1e-5));
    float outside = max(units.x, max(units.y, units.z));
    if (outside > 1.0 && uStill == 0)
        h = mean + (h - mean) / outside;
    float held = clamp(history.a, 0.0, uHeldLimit);
    // As TAA's resolve: luma above 1 weighs less, so a bright sample does not flicker.
    float wc = weight, wh = held;
    if (uStill == 0) {
        wc /= 1.0 + max(toYCoCg(current).x - 1.0, 0.0);
        wh /= 1.0 + max(h.x - 1.0, 0.0);
    }
    vec3 resolved = (current * wc + fromYCoCg(h) * wh) / max(wc + wh, 1e-6);
    imageStore(uResolved, px, vec4(resolved, min(held + weight, uMaxWeight)));
}
