#pragma once
// A wide BVH for CPU ray queries, collapsed from a binary Bvh: one SIMD slab test covers a node's
// four (SSE2) or eight (AVX2) child boxes, and leaves hold their triangles' vertices in groups as
// wide, so one SIMD watertight test covers four or eight triangles without going through the
// reference list. SSE2 is in every x86-64 CPU; the 8-wide code is compiled for AVX2 on its own and chosen at
// run time where the CPU has it, so a packaged build runs anywhere. The binary Bvh stays the
// GPU's layout.

#include "Bvh.h"
#include "BvhTraversal.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

/// N children's boxes in structure-of-arrays order, on cache lines of their own.
template <int N>
struct alignas(64) WideBvhNode
{
    /// Interior child: its node index. Leaf: kLeafBit | first group << kGroupShift | group count.
    /// First, on a cache line the slab test loads anyway: read after the test, from a line of
    /// its own it would be a second cache miss in series.
    std::uint32_t child[N];
    /// bounds[axis][lane] is the minimum, bounds[3 + axis][lane] the maximum. An empty lane has
    /// min +inf and max -inf, which no ray enters.
    alignas(16) float bounds[6][N];
};
static_assert(sizeof(WideBvhNode<4>) == 128 && sizeof(WideBvhNode<8>) == 256);

/// N triangles (as many as the nodes are wide), v[vertex * 3 + axis][lane]: the watertight test
/// reads the coordinates of the ray's permuted axes as whole vectors. Lanes past a leaf's last
/// triangle are NaN (never hit).
template <int N>
struct alignas(4 * N) WideTriangleGroup
{
    float v[9][N];
};

struct WideBvh
{
    static constexpr std::uint32_t kLeafBit = 0x80000000u;
    static constexpr std::uint32_t kGroupShift = 5;
    static constexpr std::uint32_t kMaxLeafGroups = (1u << kGroupShift) - 1;
    /// Levels below the root; the collapse never deepens the binary tree except to split leaves
    /// of more than kMaxLeafGroups groups, which adds a level per factor of the width (buildWideBvh refuses
    /// more than kMaxDepth, the traversal stack's bound).
    static constexpr std::uint32_t kMaxDepth = Bvh::maxDepth + 8;
    std::uint32_t depth = 0;
    /// 4 or 8: which of the node arrays is in use. nodes4[0] or nodes8[0] is the root; both are
    /// empty when the binary tree holds no triangles.
    int width = 4;
    std::vector<WideBvhNode<4>, CacheLineAllocator<WideBvhNode<4>>> nodes4;
    std::vector<WideBvhNode<8>, CacheLineAllocator<WideBvhNode<8>>> nodes8;
    std::size_t nodeCount() const { return width == 8 ? nodes8.size() : nodes4.size(); }
    /// The leaves' triangles: groups4 with 4-wide nodes, groups8 with 8-wide ones.
    std::vector<WideTriangleGroup<4>, CacheLineAllocator<WideTriangleGroup<4>>> groups4;
    std::vector<WideTriangleGroup<8>, CacheLineAllocator<WideTriangleGroup<8>>> groups8;
    std::size_t groupCount() const { return width == 8 ? groups8.size() : groups4.size(); }
    /// triangle[group * width + lane]: the input index of that lane's triangle (BvhHit::triangle).
    std::vector<std::uint32_t> triangle;
};

/// The widest layout this CPU traverses: 8 where it has AVX2, else 4.
int wideBvhNativeWidth();

/// Collapses `bvh` (built over `triangles`) into `width`-wide nodes (0: wideBvhNativeWidth()):
/// which binary nodes become wide nodes, which are opened into their parent's slots and which
/// subtrees (of at most 4 x width references) become one leaf is chosen for the least SAH cost of
/// the wide tree. Leaves hold their triangles in groups of `width`.
/// Width 8 on a CPU without AVX2 throws std::invalid_argument.
WideBvh buildWideBvh(const Bvh& bvh, std::span<const BvhTriangle> triangles, int width = 0);

/// As the binary tree's intersectClosest and intersectAny, with the same watertight test, so the
/// hits are those of intersectBruteForce up to ties (see BvhTraversal.h).
bool intersectClosest(const WideBvh& bvh, const BvhRay& ray, BvhHit& hit);
bool intersectAny(const WideBvh& bvh, const BvhRay& ray);

} // namespace lucent
