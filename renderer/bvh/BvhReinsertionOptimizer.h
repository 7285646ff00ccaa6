#pragma once
// Lowers a finished BVH's SAH cost by moving subtrees to better places: insertion-based
// optimization (Bittner, Hapala & Havran 2013), with candidates picked by surface area as in
// Meister & Bittner 2018. Each candidate subtree is taken out and put back where a
// branch-and-bound search says the tree's total interior surface area grows least; its old place
// is among those searched, so no move makes the tree worse. Leaves keep their boxes and
// references: only the tree above them changes, so the SAH's leaf terms stay constant and the
// interior areas are what is minimised. Single-threaded and deterministic.

#include "Bvh.h"

#include <cstddef>

namespace lucent {

struct BvhReinsertionReport
{
    double interiorAreaBefore = 0; ///< sum of interior half areas over the root's
    double interiorAreaAfter = 0;
    int passes = 0;
    std::size_t moves = 0; ///< subtrees that went to a better place
};

struct BvhReinsertionOptions
{
    int maxPasses = 16;
    /// Stop when a pass lowers the interior area by less than this fraction.
    double minPassGain = 0.0005;
    /// Candidates per pass: this fraction of the nodes, the largest by surface area.
    double candidateFraction = 0.1;
};

/// The optimised tree, or `bvh` unchanged where it has fewer than three nodes or where the
/// result would be deeper than the traversal stack allows (Bvh::maxDepth).
Bvh optimizeByReinsertion(const Bvh& bvh, const BvhReinsertionOptions& options = {},
                          BvhReinsertionReport* report = nullptr);

} // namespace lucent
