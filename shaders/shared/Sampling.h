// Random numbers and warps for the path tracer, shared by the CPU backend (C++) and GLSL. A
// sample's random stream depends only on (pixel, sample index, bounce, seed), never on which
// thread or invocation computes it, so images are reproducible for a seed.
#ifndef LUCENT_SAMPLING_H
#define LUCENT_SAMPLING_H
#include "Prelude.h"

SHARED_BEGIN

#define PT_PI 3.14159265358979f
#define PT_INV_PI 0.318309886183791f

/// PCG output permutation (RXS-M-XS) of a 32-bit state: a good integer hash on its own.
FN uint pcgHash(uint v)
{
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

/// One path vertex's generator: a PCG32-style LCG state.
struct Rng
{
    uint state;
};

/// A stream for one bounce of one sample of one pixel. The inputs are chained through the hash
/// so nearby pixels and consecutive samples get unrelated streams.
FN Rng rngSeed(uint pixel, uint sampleIndex, uint bounce, uint seed)
{
    Rng r;
    r.state = pcgHash(pcgHash(pcgHash(pcgHash(seed) ^ pixel) ^ sampleIndex) ^ bounce);
    return r;
}

FN uint rngNextUint(INOUT(Rng) r)
{
    r.state = r.state * 747796405u + 2891336453u;
    uint s = r.state;
    uint word = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u;
    return (word >> 22u) ^ word;
}

/// Uniform in [0, 1): the top 24 bits, so 1.0 is never returned.
FN float rngNext(INOUT(Rng) r)
{
    return float(rngNextUint(r) >> 8u) * (1.0f / 16777216.0f);
}

FN vec2 rngNext2(INOUT(Rng) r)
{
    float a = rngNext(r);
    float b = rngNext(r);
    return vec2(a, b);
}

/// Cosine-weighted direction about +z (Malley: a concentric disk sample lifted); pdf = z / pi.
FN vec3 sampleCosineHemisphere(vec2 u)
{
    float a = 2.0f * u.x - 1.0f;
    float b = 2.0f * u.y - 1.0f;
    float r = 0.0f;
    float phi = 0.0f;
    if (a == 0.0f && b == 0.0f) {
        r = 0.0f;
    } else if (abs(a) > abs(b)) {
        r = a;
        phi = (PT_PI / 4.0f) * (b / a);
    } else {
        r = b;
        phi = (PT_PI / 2.0f) - (PT_PI / 4.0f) * (a / b);
    }
    float x = r * cos(phi);
    float y = r * sin(phi);
    return vec3(x, y, sqrt(max(0.0f, 1.0f - x * x - y * y)));
}

/// Uniform over the unit sphere; pdf = 1 / (4 pi).
FN vec3 sampleUniformSphere(vec2 u)
{
    float z = 1.0f - 2.0f * u.x;
    float r = sqrt(max(0.0f, 1.0f - z * z));
    float phi = 2.0f * PT_PI * u.y;
    return vec3(r * cos(phi), r * sin(phi), z);
}

/// Uniform point on a triangle as barycentric weights of its second and third vertex
/// (the square-root parameterisation); pdf = 1 / area.
FN vec2 sampleTriangle(vec2 u)
{
    float s = sqrt(u.x);
    return vec2(s * (1.0f - u.y), s * u.y);
}

/// Uniform point on the unit disk (concentric map), for the thin lens.
FN vec2 sampleDisk(vec2 u)
{
    vec3 d = sampleCosineHemisphere(u);
    return vec2(d.x, d.y);
}

/// Veach's power heuristic (beta = 2) for the strategy with pdf a against one with pdf b.
FN float powerHeuristic(float a, float b)
{
    float a2 = a * a;
    float b2 = b * b;
    return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

/// An orthonormal basis t, b around unit n (Duff et al. 2017, no division by zero anywhere).
FN void orthonormalBasis(vec3 n, OUT(vec3) t, OUT(vec3) b)
{
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}

FN float luminance(vec3 c)
{
    return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

FN float maxComponent(vec3 c)
{
    return max(c.x, max(c.y, c.z));
}

SHARED_END
#endif
