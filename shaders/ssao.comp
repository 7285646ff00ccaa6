#version 450 core
// Screen-space ambient occlusion, the raw estimate (renderer/passes/SsaoPass): per pixel, 16
// points of the depth buffer on a spiral over a disk of the AO radius as seen at this pixel's
// distance. Each point that rises above the surface's plane within the radius occludes by the
// cosine between the normal and the direction to it, fading out towards the radius (the
// obscurance estimator of McGuire et al.'s "Alchemy AO" and "Scalable Ambient Obscurance",
// made unitless: the radius sets the scale, not the scene's units). The spiral turns by one of
// 16 angles on a 4x4 tile, which ssao_apply.comp's 4x4 blur averages away.
layout(local_size_x = 8, local_size_y = 8) in;

#include "octahedral.glsl"

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uVelocityNormal; // zw: geometric normal (octahedral)
layout(binding = 0, r16f) uniform writeonly image2D uRawAo;

uniform mat4 uInvViewProjRelative; // positions relative to the camera (see deferred_lighting.comp)
uniform ivec2 uSize;
uniform float uRadius;     // world units
uniform float uIntensity;  // 0: no occlusion, 1: the estimate as it is
uniform float uProjScale;  // pixels a unit length covers at distance 1
uniform float uMaxPixels;  // the disk's largest radius on screen

const int kSamples = 16;
const float kTurns = 7.0; // spiral turns over the samples, prime to kSamples so none line up
const float kCosBias = 0.05; // a plane's own samples (cosine ~0 but for rounding) occlude nothing

vec3 relativePosition(ivec2 px, float depth)
{
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 p = uInvViewProjRelative * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return p.xyz / p.w;
}

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    float depth = texelFetch(uDepth, px, 0).r;
    if (depth >= 1.0) {
        imageStore(uRawAo, px, vec4(1.0));
        return;
    }
    vec3 P = relativePosition(px, depth);
    vec3 N = decodeOctahedral(texelFetch(uVelocityNormal, px, 0).zw);
    float diskPixels = min(uProjScale * uRadius / max(length(P), 1e-6), uMaxPixels);
    if (diskPixels < 1.0 || uIntensity <= 0.0) {
        imageStore(uRawAo, px, vec4(1.0)); // the radius is under a pixel here: nothing to see
        return;
    }
    // The 4x4 Bayer order spreads the 16 spins so that neighbours differ most.
    const int bayer[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
    float spin = float(bayer[(px.y & 3) * 4 + (px.x & 3)]) * (6.2831853 / 16.0);
    float occlusion = 0.0;
    float radius2 = uRadius * uRadius;
    for (int i = 0; i < kSamples; ++i) {
        float alpha = (float(i) + 0.5) / float(kSamples);
        float angle = alpha * kTurns * 6.2831853 + spin;
        ivec2 q = px + ivec2(round(alpha * diskPixels * vec2(cos(angle), sin(angle))));
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, uSize)) || q == px)
            continue;
        float dq = texelFetch(uDepth, q, 0).r;
        if (dq >= 1.0)
            continue; // sky occludes nothing
        vec3 v = relativePosition(q, dq) - P;
        float vv = dot(v, v);
        if (vv >= radius2 || vv < 1e-12)
            continue;
        float cosine = dot(v, N) * inversesqrt(vv);
        float falloff = 1.0 - vv / radius2;
        occlusion += max(cosine - kCosBias, 0.0) * falloff;
    }
    // A point beside a wall sees it over half its samples at cosines averaging about one half:
    // twice the mean makes that the half of the cosine-weighted hemisphere the wall hides.
    float ao = clamp(1.0 - uIntensity * 2.0 * occlusion / float(kSamples), 0.0, 1.0);
    imageStore(uRawAo, px, vec4(ao));
}
