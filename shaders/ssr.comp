#version 450 core
// Screen-space reflections (renderer/passes/SsrPass): for each glossy pixel, the mirror ray is
// marched through the depth buffer, 32 steps spaced quadratically out to uMaxDistance and then
// halved 6 times around the first step that went behind a surface within a thickness; where
// it finds one, the lit image there replaces the specular ambient the lighting added (the sky
// and ground colours, or VXGI's specular cone): the pixel gains `f0 * occlusion * (lit -
// ambient)` times a confidence that fades with roughness, near the screen's edges and for
// rays that leave towards the camera. Where the ray finds nothing the ambient stays: the
// fallback is VXGI or the sky. The march is linear, not hierarchical.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uNormalRoughness;
layout(binding = 3) uniform sampler2D uDiffuseAo; // a: occlusion
layout(binding = 4) uniform sampler2D uSpecular;  // rgb: f0
layout(binding = 5) uniform sampler2D uEmissive;  // a: 1 lit, 0 unlit
layout(binding = 6) uniform sampler2D uLit;       // a copy of the lit image, read at the hits
layout(binding = 7) uniform sampler2D uConeSpecular; // VXGI's specular light (when uVxgi)
layout(binding = 0, rgba16f) uniform image2D uColor;

uniform mat4 uViewProjRelative;    // world offsets from the camera to clip space (drawn jitter included)
uniform mat4 uInvViewProjRelative;
uniform ivec2 uSize;
uniform float uMaxDistance;
uniform float uMaxRoughness;
uniform int uVxgi;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;

const int kSteps = 32;
const int kRefinements = 6;

vec3 relativePosition(vec2 uv, float depth)
{
    vec4 p = uInvViewProjRelative * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

// How far behind the depth buffer's surface the ray point Q is, along the view ray (negative:
// in front of it); `uv` is where Q projects. Returns a large negative number off screen.
float behind(vec3 Q, out vec2 uv)
{
    vec4 clip = uViewProjRelative * vec4(Q, 1.0);
    if (clip.w <= 1e-6) {
        uv = vec2(-1.0);
        return -1e30;
    }
    uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
        return -1e30;
    float d = texelFetch(uDepth, min(ivec2(uv * vec2(uSize)), uSize - 1), 0).r;
    if (d >= 1.0)
        return -1e30; // sky: nothing to hit
    return length(Q) - length(relativePosition(uv, d));
}

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    float depth = texelFetch(uDepth, px, 0).r;
    if (depth >= 1.0 || texelFetch(uEmissive, px, 0).a == 0.0)
        return;
    vec4 nr = texelFetch(uNormalRoughness, px, 0);
    float roughness = nr.w;
    if (roughness >= uMaxRoughness)
        return;
    vec3 f0 = texelFetch(uSpecular, px, 0).rgb;
    if (max(f0.r, max(f0.g, f0.b)) < 1e-3)
        return;
    vec2 uvPixel = (vec2(px) + 0.5) / vec2(uSize);
    vec3 P = relativePosition(uvPixel, depth);
    vec3 N = normalize(nr.xyz);
    vec3 V = normalize(-P);
    vec3 R = reflect(-V, N);
    // Start a little off the surface, scaled with the distance (depth precision).
    vec3 origin = P + N * (1e-3 * length(P) + 1e-4);
    float tPrev = 0.0, t = 0.0, thickness = 0.0;
    bool hit = false;
    vec2 hitUv = vec2(0.0);
    // Each pixel's steps start at its own fraction of a step (interleaved gradient noise):
    // the stair-steps a fixed march leaves on curved mirrors become fine noise TAA averages.
    float dither = fract(52.9829189 * fract(dot(vec2(px), vec2(0.06711056, 0.00583715))));
    for (int i = 1; i <= kSteps; ++i) {
        float a = (float(i) + dither) / float(kSteps + 1);
        t = uMaxDistance * a * a;
        vec2 uv;
        float b = behind(origin + R * t, uv);
        // A surface counts as hit when the ray went behind it by less than the step's length
        // plus a margin: further behind, the ray passed under something thin.
        thickness = (t - tPrev) + 0.02 * t + 0.02;
        if (b > 0.0 && b < thickness) {
            hit = true;
            break;
        }
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
            break; // off the screen or behind the camera: nothing more to find
        tPrev = t;
    }
    if (!hit)
        return;
    float lo = tPrev, hi = t;
    for (int k = 0; k < kRefinements; ++k) {
        float mid = 0.5 * (lo + hi);
        vec2 uv;
        float b = behind(origin + R * mid, uv);
        if (b > 0.0)
            hi = mid;
        else
            lo = mid;
    }
    behind(origin + R * hi, hitUv);
    vec3 reflected = textureLod(uLit, hitUv, 0.0).rgb;
    if (any(isnan(reflected)) || any(isinf(reflected)))
        return;
    // Confidence: glossy surfaces fully, fading to none at uMaxRoughness; away from the edges
    // (the ray's surface may continue off screen); not for rays towards the camera, which
    // see the backs of what the depth buffer shows.
    vec2 edge = min(hitUv, 1.0 - hitUv);
    float confidence = (1.0 - smoothstep(0.5 * uMaxRoughness, uMaxRoughness, roughness)) *
                       smoothstep(0.0, 0.08, min(edge.x, edge.y)) * smoothstep(-0.1, 0.2, dot(R, normalize(P)));
    vec3 ambient;
    if (uVxgi != 0)
        ambient = textureLod(uConeSpecular, uvPixel, 0.0).rgb;
    else
        ambient = mix(uGroundAmbient, uSkyAmbient, smoothstep(-0.2, 0.2, R.y));
    float ao = texelFetch(uDiffuseAo, px, 0).a;
    vec4 c = imageLoad(uColor, px);
    imageStore(uColor, px, vec4(max(c.rgb + confidence * f0 * ao * (reflected - ambient), 0.0), c.a));
}
