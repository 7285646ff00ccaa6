#pragma once
// Quality figures of one BVH over the triangles it was built from: the SAH cost and the
// end-point overlap (EPO) that predict ray tracing cost, plus size and shape. The benchmark
// measures our trees and Embree's with this one formula; the BVH debug view (#6) shows them.

#include "Bvh.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace lucent {

struct BvhStatistics
{
    /// The constants the costs were computed with: traversalCost per interior node visited,
    /// triangleCost per triangle tested in a leaf.
    float traversalCost = 1.0f;
    float triangleCost = 1.0f;

    /// SAH cost = C_t * sum_interior SA(n)/SA(root) + C_i * sum_leaves N(n) SA(n)/SA(root):
    /// the expected cost of a random ray that hits the root box. Its two terms separately.
    double sah = 0.0, sahInterior = 0.0, sahLeaves = 0.0;
    /// EPO (Aila, Karras & Laine 2013) = sum_n C(n) * A(triangles not in n's subtree, clipped to
    /// n's box) / A(all triangles), with C(n) = C_t for interior nodes and C_i * N(n) for leaves.
    /// A triangle counts as in the subtree when any of its references is (pre-splitting).
    double epo = 0.0;

    std::size_t nodes = 0;          ///< reachable from the root (the padding node not counted)
    std::size_t leaves = 0;
    std::size_t references = 0;     ///< triangle references in leaves, duplicates from splits included
    std::size_t triangles = 0;      ///< the input triangle count
    std::size_t referencedTriangles = 0; ///< distinct triangles the leaves reference
    std::uint32_t maxDepth = 0;     ///< edges from the root to the deepest leaf
    /// Entries a stack traversal needs: it pushes one child per interior node on the way down,
    /// so the deepest leaf needs maxDepth entries; a shader's fixed stack must hold this many.
    std::uint32_t traversalStack = 0;
    double bytesPerTriangle = 0.0;  ///< (node array + reference array bytes) / input triangles
    double meanLeafSize = 0.0;
    std::uint32_t maxLeafSize = 0;

    /// Walks the whole tree; EPO clips triangles to node boxes on `threads` threads (0: all
    /// cores). Throws std::runtime_error for a malformed tree (child or triangle index out of
    /// range, a cycle).
    static BvhStatistics compute(const Bvh& bvh, std::span<const BvhTriangle> triangles, float traversalCost,
                                 float triangleCost, int threads = 0);
    /// The figures with the formulas and constants, one per line.
    std::string describe() const;
};

} // namespace lucent
