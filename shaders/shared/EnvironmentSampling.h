// An equirectangular HDR environment as a light: radiance lookup and importance sampling, shared
// by the CPU backend (renderer/pathtrace/EnvironmentMap) and GLSL so both sample identically.
//
// Convention (+Y up, glTF's frame). A map direction m has polar angle theta = acos(m.y) from +Y
// and azimuth phi = atan2(m.z, m.x); the image coordinates are
//     u = 0.5 + phi / (2 pi)   (left to right),   v = theta / pi   (top row = +Y, bottom = -Y),
// so the image centre looks along +X and u = 0.75 along +Z. This is Blender's equirectangular
// Environment Texture after its glTF importer's axis change (Blender (x, y, z) = glTF (x, -z, y)):
// the same .hdr/.exr gives the same world in Cycles. Texel (i, j) covers u in [i, i+1) / W and
// v in [j, j+1) / H; the lookup is bilinear between texel centres, periodic in u, clamped in v.
// A rotation `a` about +Y reads the map at m = R_y(a) d for the world direction d, as a Blender
// Mapping node (Point, rotation Z = a) in front of the texture does.
//
// Sampling is piecewise constant over texels: the marginal CDF picks a row, that row's
// conditional CDF a column, and the direction is uniform in solid angle inside the texel
// (cos theta uniform over the row's band, phi uniform over the column). The texel weights
// (built by EnvironmentMap) are the bilinear radiance's mean luminance over the texel times its
// solid angle, so the pdf follows radiance x solid angle and is nowhere zero where the lookup
// is not.
//
// Table layout, floats, W = width, H = height:
//     [0, 3WH)            texels, linear RGB, row-major from the top row
//     [3WH, 3WH + H)      marginal CDF over rows, inclusive prefix sums, last = 1
//     [3WH + H, 4WH + H)  per row the conditional CDF over its columns, inclusive, last = 1
// C++ passes the table as a pointer (ENV_TABLE / ENV_PASS); GLSL reads one buffer through the
// ENV_AT(i) macro the including shader defines before including this file.
#ifndef LUCENT_ENVIRONMENT_SAMPLING_H
#define LUCENT_ENVIRONMENT_SAMPLING_H
#include "Sampling.h"

#ifdef __cplusplus
#define ENV_TABLE const float *envTable,
#define ENV_PASS envTable,
#define ENV_AT(i) envTable[i]
#else
#define ENV_TABLE
#define ENV_PASS
#endif

SHARED_BEGIN

struct EnvironmentParams
{
    int width;
    int height;
    float strength;    // multiplies the radiance, not the pdf
    float cosRotation; // of the rotation about +Y (see above)
    float sinRotation;
};

FN int envMarginalBase(EnvironmentParams e)
{
    return 3 * e.width * e.height;
}

FN int envConditionalBase(EnvironmentParams e)
{
    return 3 * e.width * e.height + e.height;
}

/// World direction to map direction: R_y(rotation).
FN vec3 envToMap(EnvironmentParams e, vec3 d)
{
    return vec3(e.cosRotation * d.x + e.sinRotation * d.z, d.y, e.cosRotation * d.z - e.sinRotation * d.x);
}

/// Map direction to world direction: the inverse rotation.
FN vec3 envFromMap(EnvironmentParams e, vec3 m)
{
    return vec3(e.cosRotation * m.x - e.sinRotation * m.z, m.y, e.sinRotation * m.x + e.cosRotation * m.z);
}

/// (u, v) in [0, 1] of a unit map direction; a non-finite direction gives (0, 0).
FN vec2 envMapUv(vec3 m)
{
    float u = 0.5f + atan(m.z, m.x) * (0.5f * PT_INV_PI);
    // theta through atan rather than acos: well conditioned at the poles, and GPU acos is coarse.
    float v = atan(sqrt(m.x * m.x + m.z * m.z), m.y) * PT_INV_PI;
    // Written so NaN fails every comparison and lands on 0.
    u = u >= 0.0f ? min(u, 1.0f) : 0.0f;
    v = v >= 0.0f ? min(v, 1.0f) : 0.0f;
    return vec2(u, v);
}

FN vec3 envTexel(ENV_TABLE EnvironmentParams e, int x, int y)
{
    int i = 3 * (y * e.width + x);
    return vec3(ENV_AT(i), ENV_AT(i + 1), ENV_AT(i + 2));
}

/// Radiance arriving from world direction d (unit), strength applied.
FN vec3 envRadiance(ENV_TABLE EnvironmentParams e, vec3 d)
{
    vec2 uv = envMapUv(envToMap(e, d));
    float x = uv.x * float(e.width) - 0.5f;
    float y = uv.y * float(e.height) - 0.5f;
    float fx = floor(x);
    float fy = floor(y);
    float ax = x - fx;
    float ay = y - fy;
    // x is in [-0.5, W - 0.5]: x0 in [-1, W - 1]; y likewise.
    int x0 = int(fx);
    int y0 = int(fy);
    int x1 = x0 + 1 >= e.width ? 0 : x0 + 1;
    x0 = x0 < 0 ? e.width - 1 : x0;
    int y1 = min(y0 + 1, e.height - 1);
    y0 = max(y0, 0);
    vec3 top = mix(envTexel(ENV_PASS e, x0, y0), envTexel(ENV_PASS e, x1, y0), ax);
    vec3 bottom = mix(envTexel(ENV_PASS e, x0, y1), envTexel(ENV_PASS e, x1, y1), ax);
    return mix(top, bottom, ay) * e.strength;
}

/// The first of `count` CDF entries starting at `base` that is above x (std::upper_bound), so
/// an entry of zero probability is never picked; count - 1 at most.
FN int envUpperBound(ENV_TABLE int base, int count, float x)
{
    int lo = 0;
    int hi = count;
    while (lo < hi) {
        int mid = (lo + hi) / 2;
        if (ENV_AT(base + mid) <= x)
            lo = mid + 1;
        else
            hi = mid;
    }
    return min(lo, count - 1);
}

/// Probability of entry i of the CDF at base (its step).
FN float envCdfStep(ENV_TABLE int base, int i)
{
    float below = i > 0 ? ENV_AT(base + i - 1) : 0.0f;
    return ENV_AT(base + i) - below;
}

/// Solid angle of one texel of row j.
FN float envTexelSolidAngle(EnvironmentParams e, int j)
{
    float z0 = cos(PT_PI * float(j) / float(e.height));
    float z1 = cos(PT_PI * float(j + 1) / float(e.height));
    return 2.0f * PT_PI / float(e.width) * (z0 - z1);
}

/// Solid-angle density of texel (i, j).
FN float envTexelPdf(ENV_TABLE EnvironmentParams e, int i, int j)
{
    float p = envCdfStep(ENV_PASS envMarginalBase(e), j) * envCdfStep(ENV_PASS envConditionalBase(e) + j * e.width, i);
    float omega = envTexelSolidAngle(e, j);
    return omega > 0.0f ? p / omega : 0.0f;
}

/// The solid-angle pdf with which envSample returns world direction d (unit).
FN float envPdf(ENV_TABLE EnvironmentParams e, vec3 d)
{
    vec2 uv = envMapUv(envToMap(e, d));
    int i = min(int(uv.x * float(e.width)), e.width - 1);
    int j = min(int(uv.y * float(e.height)), e.height - 1);
    return envTexelPdf(ENV_PASS e, i, j);
}

/// A world direction for two uniform numbers in [0, 1), its radiance (strength applied) and
/// its solid-angle pdf (0: nothing to sample).
FN float envSample(ENV_TABLE EnvironmentParams e, vec2 u, OUT(vec3) direction, OUT(vec3) radiance)
{
    int mb = envMarginalBase(e);
    int j = envUpperBound(ENV_PASS mb, e.height, u.x);
    float rowBelow = j > 0 ? ENV_AT(mb + j - 1) : 0.0f;
    float rowSpan = ENV_AT(mb + j) - rowBelow;
    int cb = envConditionalBase(e) + j * e.width;
    int i = envUpperBound(ENV_PASS cb, e.width, u.y);
    float colBelow = i > 0 ? ENV_AT(cb + i - 1) : 0.0f;
    float colSpan = ENV_AT(cb + i) - colBelow;
    // Where inside the chosen entries the numbers fell: uniform again, for the texel.
    float fr = rowSpan > 0.0f ? clamp((u.x - rowBelow) / rowSpan, 0.0f, 0.99999994f) : 0.5f;
    float fc = colSpan > 0.0f ? clamp((u.y - colBelow) / colSpan, 0.0f, 0.99999994f) : 0.5f;
    float z0 = cos(PT_PI * float(j) / float(e.height));
    float z1 = cos(PT_PI * float(j + 1) / float(e.height));
    float cosTheta = z0 + (z1 - z0) * fr;
    float sinTheta = sqrt(max(0.0f, 1.0f - cosTheta * cosTheta));
    float phi = 2.0f * PT_PI * ((float(i) + fc) / float(e.width) - 0.5f);
    direction = envFromMap(e, vec3(sinTheta * cos(phi), cosTheta, sinTheta * sin(phi)));
    radiance = envRadiance(ENV_PASS e, direction);
    // The chosen texel's density, computed as envPdf computes it.
    return envTexelPdf(ENV_PASS e, i, j);
}

SHARED_END
#endif
