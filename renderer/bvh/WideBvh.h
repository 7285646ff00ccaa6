#pragma once
// A 4-wide BVH for CPU ray queries, collapsed from a binary Bvh: one SSE slab test covers four
// child boxes, and leaves hold their triangles' vertices in groups of four, so one SSE watertight
// test covers four triangles without going through the reference list. SSE2 only, which every
// x86-64 CPU has, so a packaged build runs anywhere. The binary Bvh stays the GPU's layout.

#include "Bvh.h"
#include "BvhTraversal.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

/// Four children's boxes in structure-of-arrays order, 128 bytes (two cache lines).
struct alignas(64) WideBvhNode
{
    /// bounds[axis][lane] is the minimum, bounds[3 + axis][lane] the maximum. An empty lane has
    /// min +inf and max -inf, which no ray enters.
    float bounds[6][4];
    /// Interior child: its node index. Leaf: kLeafBit | first group << kGroupShift | group count.
    std::uint32_t child[4];
    std::uint32_t unused[4];
};
static_assert(sizeof(WideBvhNode) == 128);

/// Four triangles, v[vertex * 3 + axis][lane]: the watertight test reads the coordinates of the
/// ray's permuted axes as whole vectors. Lanes past a leaf's last triangle are NaN (never hit).
struct alignas(16) WideTriangleGroup
{
    float v[9][4];
};

struct WideBvh
{
    static constexpr std::uint32_t kLeafBit = 0x80000000u;
    static constexpr std::uint32_t kGroupShift = 5;
    static constexpr std::uint32_t kMaxLeafGroups = (1u << kGroupShift) - 1;
    /// Levels below the root; the collapse never deepens the binary tree except to split leaves
    /// of more than kMaxLeafGroups groups, which adds a level per factor 4 (buildWideBvh refuses
    /// more than kMaxDepth, the traversal stack's bound).
    static constexpr std::uint32_t kMaxDepth = Bvh::maxDepth + 8;
    std::uint32_t depth = 0;
    /// nodes[0] is the root; empty when the binary tree holds no triangles.
    std::vector<WideBvhNode, CacheLineAllocator<WideBvhNode>> nodes;
    std::vector<WideTriangleGroup, CacheLineAllocator<WideTriangleGroup>> groups;
    /// triangle[group * 4 + lane]: the input index of that lane's triangle (BvhHit::triangle).
    std::vector<std::uint32_t> triangle;
};

/// Collapses `bvh` (built over `triangles`) into 4-wide nodes: each node takes its binary node's
/// two children and keeps opening the interior child of largest surface area until it has four.
WideBvh buildWideBvh(const Bvh& bvh, std::span<const BvhTriangle> triangles);

/// As the binary tree's intersectClosest and intersectAny, with the same watertight test, so the
/// hits are those of intersectBruteForce up to ties (see BvhTraversal.h).
bool intersectClosest(const WideBvh& bvh, const BvhRay& ray, BvhHit& hit);
bool intersectAny(const WideBvh& bvh, const BvhRay& ray);

} // namespace lucent
