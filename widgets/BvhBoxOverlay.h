#pragma once
// The BVH dock's node boxes as viewport overlay lines: the boxes of the binary tree's nodes
// whose depth lies in a range, each as its 12 edges (24 vertices), coloured by depth. BLAS
// boxes are in object space and are drawn once per instance through its world matrix; the
// TLAS's are in world space. Past a cap the shallowest boxes are kept (a whole level before
// any of the next), so a capped view still shows the tree's coarse structure.

#include "BvhInspection.h"
#include "document/Scene.h"
#include "passes/OverlayPass.h"

#include <cstddef>
#include <vector>

namespace lucent {

enum class BvhBoxScope {
    AllMeshes,    ///< every instance's BLAS
    SelectedNode, ///< the BLAS of the selected node's mesh, where that node places it
    TopLevel,     ///< the TLAS over the instances
};

struct BvhBoxOverlay
{
    std::vector<OverlayVertex> lines; ///< vertex pairs, 24 per box
    std::size_t drawn = 0;   ///< boxes in `lines`
    std::size_t inRange = 0; ///< boxes in the depth range (drawn + those past the cap)

    /// `selected` matters for BvhBoxScope::SelectedNode only.
    static BvhBoxOverlay make(const BvhInspection& inspection, BvhBoxScope scope, NodeId selected, int minDepth,
                              int maxDepth, std::size_t cap);
    /// The colour of depth `depth`: hues a golden angle apart, so neighbouring levels differ.
    static glm::vec4 depthColour(int depth);
};

} // namespace lucent
