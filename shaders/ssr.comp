#version 450 core
// Screen-space reflections (renderer/passes/SsrPass): for each glossy pixel, the mirror ray is
// marched through the depth buffer, 32 steps spaced quadratically out to uMaxDistance and then
// halved 6 times around the first step that went behind a surface within a thickness; where
// it finds one, the lit image there replaces the specular ambient the lighting added (the sky
// and ground colours, or VXGI's specular cone): the pixel gains `f0 * occlusion * (lit -
// ambient)` times a confidence that fades with roughness, near the screen's edges and for
// rays that leave towards the camera. Where the ray finds nothing the ambient stays: the
// fallback is VXGI or the sky.
//
// The march is hierarchical (Uludag's Hi-Z tracing, GPU Pro 5) unless LINEAR_MARCH is defined:
// the ray goes in screen space, where its window depth is linear too, through the cells of the
// nearest-depth pyramid (HiZPass, Nearest). Where it stays in front of a cell's nearest surface
// it passes over the whole cell and climbs to the next coarser level; where it would meet that
// surface inside the cell it descends, down to single pixels, where a surface it went behind by
// less than a thickness is the hit. Every pixel the ray crosses is seen, so thin or distant
// surfaces between a linear march's steps are found, in a few dozen texel reads.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uNormalRoughness;
layout(binding = 3) uniform sampler2D uDiffuseAo; // a: occlusion
layout(binding = 4) uniform sampler2D uSpecular;  // rgb: f0
layout(binding = 5) uniform sampler2D uEmissive;  // a: 1 lit, 0 unlit
layout(binding = 6) uniform sampler2D uLit;       // a copy of the lit image, read at the hits
layout(binding = 7) uniform sampler2D uConeSpecular; // VXGI's specular light (when uVxgi)
#ifndef LINEAR_MARCH
layout(binding = 8) uniform sampler2D uNearest; // HiZPass (Nearest): each texel the nearest depth under it
#endif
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
const int kMaxIterations = 96;

vec3 relativePosition(vec2 uv, float depth)
{
    vec4 p = uInvViewProjRelative * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

#ifdef LINEAR_MARCH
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

// The linear march (kept to compare against): 32 quadratic steps, then halvings.
bool traceLinear(vec3 origin, vec3 R, ivec2 px, out vec2 hitUv)
{
    float tPrev = 0.0, t = 0.0, thickness = 0.0;
    bool hit = false;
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
        return false;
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
    return true;
}
#endif

#ifndef LINEAR_MARCH
vec3 toScreen(vec4 clip)
{
    return vec3((clip.xy / clip.w * 0.5 + 0.5) * vec2(uSize), clip.z / clip.w * 0.5 + 0.5);
}

// The mirror ray from `origin` (camera-relative) along R, to uMaxDistance: whether it hits a
// surface on screen, and where (uv).
bool traceHierarchical(vec3 origin, vec3 R, out vec2 hitUv)
{
    hitUv = vec2(0.0);
    vec4 c0 = uViewProjRelative * vec4(origin, 1.0);
    vec4 c1 = uViewProjRelative * vec4(origin + R * uMaxDistance, 1.0);
    // A ray towards the camera ends just in front of its plane (past it nothing projects).
    const float kNearW = 1e-4;
    if (c1.w < kNearW)
        c1 = mix(c0, c1, (c0.w - kNearW) / (c0.w - c1.w));
    vec3 s0 = toScreen(c0), d = toScreen(c1) - s0;
    float pixels = max(abs(d.x), abs(d.y));
    if (!(pixels >= 1.0))
        return false; // along the view direction: it stays on its own pixel
    // Where the ray leaves the screen.
    float tEnd = 1.0;
    for (int a = 0; a < 2; ++a) {
        if (d[a] > 0.0)
            tEnd = min(tEnd, (float(uSize[a]) - s0[a]) / d[a]);
        else if (d[a] < 0.0)
            tEnd = min(tEnd, -s0[a] / d[a]);
    }
    int levels = textureQueryLevels(uNearest);
    float t = 1.0 / pixels; // one pixel out: the start's own surface is not a hit
    int level = 0;
    for (int i = 0; i < kMaxIterations && t < tEnd; ++i) {
        vec3 p = s0 + d * t;
        ivec2 size = textureSize(uNearest, level);
        ivec2 cell = min(ivec2(p.xy) >> level, size - 1);
        float nearest = texelFetch(uNearest, cell, level).r;
        // Where the ray leaves the cell's square, a hair into the next one.
        vec2 lo = vec2(cell << level), hi = lo + float(1 << level);
        float tx = d.x > 0.0 ? (hi.x - s0.x) / d.x : d.x < 0.0 ? (lo.x - s0.x) / d.x : 1e30;
        float ty = d.y > 0.0 ? (hi.y - s0.y) / d.y : d.y < 0.0 ? (lo.y - s0.y) / d.y : 1e30;
        float tCell = max(min(tx, ty), t) + 1e-3 / pixels;
        if (p.z < nearest) {
            // In front of everything under the cell: over it, unless it reaches the cell's
            // nearest depth inside it.
            float tz = d.z > 0.0 ? (nearest - s0.z) / d.z : 1e30;
            if (tz >= tCell) {
                t = tCell;
                level = min(level + 1, levels - 1);
                continue;
            }
            t = max(tz, t);
            if (level > 0) {
                --level;
                continue;
            }
            p = s0 + d * t;
        } else if (level > 0) {
            --level;
            continue;
        }
        // One pixel whose surface is at or in front of the ray: a hit if the ray went behind it
        // by less than a thickness (more, and it passed under something thin: on it goes).
        vec3 Q = relativePosition(p.xy / vec2(uSize), p.z);
        float surfaceDepth = texelFetch(uDepth, cell, 0).r;
        vec3 S = relativePosition((vec2(cell) + 0.5) / vec2(uSize), surfaceDepth);
        vec3 Qnext = relativePosition((s0.xy + d.xy * (t + 1.0 / pixels)) / vec2(uSize), s0.z + d.z * (t + 1.0 / pixels));
        float thickness = length(Qnext - Q) + 0.02 * length(Q - origin) + 0.02;
        float behindBy = length(Q) - length(S);
        if (surfaceDepth < 1.0 && behindBy < thickness) {
            hitUv = p.xy / vec2(uSize);
            return true;
        }
        t = tCell;
    }
    return false;
}
#endif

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
    vec2 hitUv = vec2(0.0);
#ifdef LINEAR_MARCH
    if (!traceLinear(origin, R, px, hitUv))
        return;
#else
    if (!traceHierarchical(origin, R, hitUv))
        return;
#endif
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
