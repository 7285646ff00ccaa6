#include "BvhBuildTree.h"

#include <algorithm>
#include <utility>

namespace lucent {

BvhBuildTree::BvhBuildTree(std::size_t references) : nodes_(2 * std::max<std::size_t>(references, 1) + 2) {}

Bvh BvhBuildTree::compact(std::span<const std::uint32_t> triangleAt) const
{
    Bvh bvh;
    bvh.nodes.reserve(next_.load());
    bvh.nodes.resize(2); // root, padding (zeroed: identical bytes every build)
    bvh.triangleRefs.reserve(triangleAt.size());

    // (build node, output slot); the left child is popped first, so each left subtree's pairs
    // follow its parent's pair and near subtrees stay near in memory.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0u, 0u}};
    std::vector<std::uint32_t> leaf;
    while (!stack.empty()) {
        auto [from, to] = stack.back();
        stack.pop_back();
        const shared::GpuBvhNode& in = nodes_[from];
        shared::GpuBvhNode& out = bvh.nodes[to];
        out.min = in.min;
        out.max = in.max;
        if (in.triangleCount > 0) {
            leaf.assign(triangleAt.begin() + in.firstChildOrTriangle,
                        triangleAt.begin() + in.firstChildOrTriangle + in.triangleCount);
            std::sort(leaf.begin(), leaf.end());
            leaf.erase(std::unique(leaf.begin(), leaf.end()), leaf.end());
            out.firstChildOrTriangle = std::uint32_t(bvh.triangleRefs.size());
            out.triangleCount = std::uint32_t(leaf.size());
            bvh.triangleRefs.insert(bvh.triangleRefs.end(), leaf.begin(), leaf.end());
            continue;
        }
        std::uint32_t pair = std::uint32_t(bvh.nodes.size());
        out.firstChildOrTriangle = pair;
        out.triangleCount = 0;
        bvh.nodes.resize(pair + 2); // `out` is not used past here: resize may move it
        stack.push_back({in.firstChildOrTriangle + 1, pair + 1});
        stack.push_back({in.firstChildOrTriangle, pair});
    }
    bvh.nodes.shrink_to_fit();
    bvh.triangleRefs.shrink_to_fit();
    return bvh;
}

} // namespace lucent
