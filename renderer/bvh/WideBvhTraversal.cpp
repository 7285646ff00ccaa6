// intersectClosest and intersectAny on a WideBvh: the kernel (WideBvhTraversalKernel.h) compiled
// 4-wide for SSE2 and 8-wide for AVX2, the latter only called where the CPU has AVX2 (buildWideBvh
// builds 8-wide nodes only there); 4-wide in plain C++ on other processors.
#include "WideBvh.h"

#include "RayTriangle.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

// x86: SSE2 for 4 lanes, AVX2 for 8 (GCC and Clang); elsewhere 4 plain lanes.
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#if defined(__SSE2__)
#define LUCENT_WIDE_SSE2 1
#endif
#if defined(__GNUC__)
#define LUCENT_WIDE_AVX2 1
#endif
#endif

namespace lucent {

namespace wide4 {
#define LUCENT_WIDE_N 4
#include "WideBvhTraversalKernel.h"
#undef LUCENT_WIDE_N
} // namespace wide4

// AVX2 without FMA: a fused multiply-add would round the triangle test differently from the
// scalar one.
#if defined(LUCENT_WIDE_AVX2)
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
namespace wide8 {
#define LUCENT_WIDE_N 8
#include "WideBvhTraversalKernel.h"
#undef LUCENT_WIDE_N
} // namespace wide8
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif

namespace {
template <bool AnyHit>
bool traverse(const WideBvh& bvh, const BvhRay& ray, BvhHit& hit)
{
#if defined(LUCENT_WIDE_AVX2)
    if (bvh.width == 8)
        return !bvh.nodes8.empty() && wide8::traverse<AnyHit>(bvh.nodes8.data(), bvh, ray, hit);
#endif
    return !bvh.nodes4.empty() && wide4::traverse<AnyHit>(bvh.nodes4.data(), bvh, ray, hit);
}
} // namespace

bool intersectClosest(const WideBvh& bvh, const BvhRay& ray, BvhHit& hit)
{
    return traverse<false>(bvh, ray, hit);
}

bool intersectAny(const WideBvh& bvh, const BvhRay& ray)
{
    BvhHit unused;
    return traverse<true>(bvh, ray, unused);
}

} // namespace lucent
