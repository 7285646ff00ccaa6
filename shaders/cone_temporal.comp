#version 450 core
// VXGI's temporal accumulation (renderer/passes/ConeTracePass), at the traced resolution: this
// frame's jittered cone light blended into the history reprojected by the G-buffer's velocity,
// an exponential moving average over up to uMaxFrames frames. A history sample counts only
// where it saw the same surface: its stored distance to the camera that traced it must match
// this surface's distance to that camera (disocclusion: the history is dropped there).
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uVelocityNormal; // xy: uv motion since the last frame
layout(binding = 5) uniform sampler2D uDiffuseLight;   // this frame: rgb, a: distance (-1: sky)
layout(binding = 6) uniform sampler2D uSpecularLight;  // this frame: rgb
layout(binding = 7) uniform sampler2D uHistoryDiffuse;  // rgb, a: distance to the camera that traced it
layout(binding = 8) uniform sampler2D uHistorySpecular; // rgb, a: frames accumulated
layout(binding = 0, rgba16f) uniform writeonly image2D uOutDiffuse;
layout(binding = 1, rgba16f) uniform writeonly image2D uOutSpecular;

uniform mat4 uInvViewProj;
uniform vec3 uPrevCameraPos;
uniform ivec2 uSize;
uniform ivec2 uTraceSize;
uniform int uScale;
uniform int uMaxFrames;
uniform int uHistoryValid; // 0: no usable history (first frame, resize, the grid changed)

void main()
{
    ivec2 q = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(q, uTraceSize)))
        return;
    vec4 d = texelFetch(uDiffuseLight, q, 0);
    vec3 s = texelFetch(uSpecularLight, q, 0).rgb;
    if (d.a < 0.0 || uHistoryValid == 0) {
        imageStore(uOutDiffuse, q, d);
        imageStore(uOutSpecular, q, vec4(s, 1.0));
        return;
    }
    ivec2 px = min(q * uScale + uScale / 2, uSize - 1);
    float depth = texelFetch(uDepth, px, 0).r;
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 world = uInvViewProj * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    float expected = distance(world.xyz / world.w, uPrevCameraPos);

    // Where this pixel was last frame, in traced pixels (traced pixel k sits at render pixel
    // k * uScale + uScale / 2).
    vec2 prevUv = (vec2(px) + 0.5) / vec2(uSize) - texelFetch(uVelocityNormal, px, 0).xy;
    vec2 g = (prevUv * vec2(uSize) - 0.5 - float(uScale / 2)) / float(uScale);
    ivec2 q0 = ivec2(floor(g));
    vec2 f = g - vec2(q0);
    vec4 hd = vec4(0.0), hs = vec4(0.0);
    float total = 0.0;
    for (int i = 0; i < 4; ++i) {
        ivec2 o = ivec2(i & 1, i >> 1);
        ivec2 h = q0 + o;
        if (any(lessThan(h, ivec2(0))) || any(greaterThanEqual(h, uTraceSize)))
            continue;
        vec4 a = texelFetch(uHistoryDiffuse, h, 0);
        if (a.a < 0.0 || abs(a.a - expected) > 0.02 * expected + 1e-4)
            continue; // sky, or another surface: disoccluded
        float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
        hd += w * a;
        hs += w * texelFetch(uHistorySpecular, h, 0);
        total += w;
    }
    float frames = 1.0;
    vec3 diffuse = d.rgb, specular = s;
    if (total > 0.05) {
        hd /= total;
        hs /= total;
        frames = min(hs.a + 1.0, float(uMaxFrames));
        diffuse = mix(hd.rgb, d.rgb, 1.0 / frames);
        specular = mix(hs.rgb, s, 1.0 / frames);
    }
    imageStore(uOutDiffuse, q, vec4(diffuse, d.a));
    imageStore(uOutSpecular, q, vec4(specular, frames));
}
