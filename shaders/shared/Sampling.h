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

/// The bits of v in reverse order (bit 0 becomes bit 31).
FN uint reverseBits(uint v)
{
#ifdef __cplusplus
    v = ((v >> 1u) & 0x55555555u) | ((v & 0x55555555u) << 1u);
    v = ((v >> 2u) & 0x33333333u) | ((v & 0x33333333u) << 2u);
    v = ((v >> 4u) & 0x0f0f0f0fu) | ((v & 0x0f0f0f0fu) << 4u);
    v = ((v >> 8u) & 0x00ff00ffu) | ((v & 0x00ff00ffu) << 8u);
    return (v >> 16u) | (v << 16u);
#else
    return bitfieldReverse(v);
#endif
}

// Stratified samples: Owen-scrambled Sobol' points in two dimensions, each pair of dimensions
// of a path decorrelated from the others by shuffling the sample index (Burley 2020, "Practical
// Hash-based Owen Scrambling"). Over a pixel's first 2^k samples every pair is a (0,k,2)-net:
// one point in each of the 2^k elementary intervals of every shape, so the light a pixel sees
// through one bounce (which light, where on it, which lobe, which direction) is integrated with
// stratified rather than independent numbers, and error falls faster than 1/sqrt(spp) where the
// integrand is smooth. Any sample index is computed directly: progressive rendering, tiles and
// GPU invocations need no state.

/// A hash-based permutation in which output bit k depends only on input bits 0..k (the
/// Laine-Karras construction with Burley's constants); applied to bit-reversed values it is a
/// nested uniform (Owen) scramble.
FN uint laineKarrasPermutation(uint x, uint seed)
{
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

FN uint nestedUniformScramble(uint x, uint seed)
{
    return reverseBits(laineKarrasPermutation(reverseBits(x), seed));
}

/// Sobol's second dimension as a 32-bit fraction (generator matrix: Pascal's triangle mod 2).
FN uint sobolSecondDimension(uint index)
{
    uint result = 0u;
    uint v = 0x80000000u;
    for (uint i = index; i != 0u; i >>= 1u) {
        if ((i & 1u) != 0u)
            result ^= v;
        v ^= v >> 1u;
    }
    return result;
}

/// reverseBits(sobolSecondDimension(index)), without the reversal and without the loop. Row i
/// of the reversed generator matrix is the polynomial (1 + z)^i over GF(2), so the result is
/// the index's bits as a polynomial B evaluated at 1 + z: a Taylor shift by one. Since
/// (1 + z)^k = 1 + z^k for k a power of two, it splits into halves, B(1 + z) = L(1 + z) +
/// (1 + z^k) H(1 + z): each level adds every block's upper half into its lower half, five
/// levels for 32 bits. The loop this replaces ran once per bit of the scrambled (full 32-bit)
/// index, and was the largest part of the CPU path tracer's own time on the Cornell box.
FN uint sobolSecondDimensionReversed(uint index)
{
    uint x = index;
    x ^= (x >> 1u) & 0x55555555u;
    x ^= (x >> 2u) & 0x33333333u;
    x ^= (x >> 4u) & 0x0f0f0f0fu;
    x ^= (x >> 8u) & 0x00ff00ffu;
    x ^= x >> 16u;
    return x;
}

/// The key of one pair of dimensions of one pixel's samples: bounce 0xffff is the camera ray,
/// pair numbers the 2D samples one path vertex draws.
FN uint sampleKey(uint pixel, uint bounce, uint pair, uint seed)
{
    return pcgHash(pcgHash(pcgHash(pcgHash(seed) ^ pixel) ^ bounce) ^ pair);
}

/// sampleKey in two steps, for a path vertex that draws several pairs: vertexSampleKey once,
/// then pairSampleKey per pair (the same keys, one hash a pair instead of four).
FN uint vertexSampleKey(uint pixel, uint bounce, uint seed)
{
    return pcgHash(pcgHash(pcgHash(seed) ^ pixel) ^ bounce);
}

FN uint pairSampleKey(uint vertexKey, uint pair)
{
    return pcgHash(vertexKey ^ pair);
}

/// The bounce number a path vertex's samples are keyed by: its depth, and above bit 16 the
/// surfaces passed through before it at that depth (blended surfaces sample light as they are
/// passed, so each such vertex needs numbers of its own). Paths without them keep depth.
FN uint transparentVertex(int depth, int transparentHits)
{
    return uint(depth) | (uint(transparentHits) << 16u);
}

// The 2D samples of a path: the camera ray's under bounce PT_CAMERA_BOUNCE, then per vertex.
#define PT_CAMERA_BOUNCE 0xffffu
#define PT_PAIR_FILTER 0u
#define PT_PAIR_LENS 1u
#define PT_PAIR_SELECT 0u    // x: area light and triangle, y: BSDF lobe
#define PT_PAIR_LIGHT 1u     // the point on the area light
#define PT_PAIR_BSDF 2u      // the BSDF direction
#define PT_PAIR_ROULETTE 3u  // x: Russian roulette
#define PT_PAIR_PUNCTUAL 4u  // x: which punctual light, when there are too many to sample all
#define PT_PAIR_OPACITY 8u   // + the path's transparent-hit count, x: stochastic transparency

/// Sample `sampleIndex` of the stratified 2D sequence `key`, in [0, 1)^2.
FN vec2 stratified2D(uint sampleIndex, uint key)
{
    uint index = nestedUniformScramble(sampleIndex, key);
    // The scrambles of x = reverseBits(index) (van der Corput) and y = sobolSecondDimension(index)
    // with the bit reversals that cancel left out: nestedUniformScramble(reverseBits(i), s) is
    // reverseBits(laineKarrasPermutation(i, s)), and Sobol's dimension is built reversed.
    uint x = reverseBits(laineKarrasPermutation(index, pcgHash(key ^ 0x5bd1e995u)));
    uint y = reverseBits(laineKarrasPermutation(sobolSecondDimensionReversed(index), pcgHash(key ^ 0x68e31da4u)));
    return vec2(float(x >> 8u), float(y >> 8u)) * (1.0f / 16777216.0f);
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

/// Ray origins leave a surface by this fraction of the hit triangle's largest world coordinate
/// (its position scale): about 17 float ulps there, three times the error of a position
/// interpolated from the triangle's corners, yet small against the scene's features. The
/// former fixed 1e-4 of |p| moved origins so far that a surface 0.9 units from a lamp received
/// 5% too little of its light at coordinates of 500 (48% at 5000): BSDF rays saw the lamp from
/// the moved point.
#define PT_RAY_OFFSET 2e-6f

/// A point just off the surface on the side `n` points to, for a surface of position scale
/// `scale` (SceneBvhHit::positionScale).
FN vec3 offsetRay(vec3 p, vec3 n, float scale)
{
    return p + n * (PT_RAY_OFFSET * max(scale, 1e-4f));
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
