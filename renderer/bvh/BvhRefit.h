#pragma once
// Refitting: a tree built once over a skinned or morphed mesh keeps its topology and has its
// boxes recomputed from the deformed triangles, bottom-up, instead of a rebuild each frame.
// The hits stay exact (every box is again the tight box of what lies below it); only the tree's
// quality drifts as the pose moves away from the one it was built for.

#include "Bvh.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

/// Recomputes every box of `bvh` from `triangles`, which must be the array the tree was built
/// over with its vertices moved (same count, same order). Build refitted meshes with
/// allowSplits = false: a pre-split leaf would grow to whole triangles (still correct, looser).
/// A triangle whose vertices are no longer finite stays out of the boxes (as a build would
/// exclude it); a leaf left with none gets an inverted box that no ray enters.
void refitBvh(Bvh& bvh, std::span<const BvhTriangle> triangles);

/// The parent of every node (~0u for the root and the padding node): what a bottom-up pass that
/// starts at the leaves (the GPU refit) walks up by.
std::vector<std::uint32_t> bvhParents(const Bvh& bvh);

/// Whether the tree is the empty one buildBvh makes (an inverted interior root, child index 0).
inline bool bvhIsEmpty(const Bvh& bvh)
{
    return bvh.nodes.size() < 2 || (bvh.nodes[0].triangleCount == 0 && bvh.nodes[0].firstChildOrTriangle == 0);
}

} // namespace lucent
