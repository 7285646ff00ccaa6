#include "BvhBoxOverlay.h"

#include <QColor>

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

/// One tree to draw: its nodes and depths, placed in the world by `world`.
struct PlacedTree
{
    const Bvh* bvh;
    const std::vector<std::uint8_t>* depths;
    glm::mat4 world;
};

std::vector<PlacedTree> treesInScope(const BvhInspection& inspection, BvhBoxScope scope, NodeId selected)
{
    std::vector<PlacedTree> trees;
    if (scope == BvhBoxScope::TopLevel) {
        trees.push_back({&inspection.bvh().tlas(), &inspection.tlasDepths(), glm::mat4(1.0f)});
        return trees;
    }
    const auto& blases = inspection.bvh().blases();
    for (const RenderInstance& instance : inspection.scene().instances) {
        if (instance.mesh >= blases.size() || !blases[instance.mesh].built)
            continue;
        if (scope == BvhBoxScope::SelectedNode && (selected == kNoNode || instance.node != selected))
            continue;
        trees.push_back({&blases[instance.mesh].bvh, &inspection.blasDepths(instance.mesh), instance.world});
    }
    return trees;
}

void appendBox(std::vector<OverlayVertex>& out, const shared::GpuBvhNode& node, const glm::mat4& world,
               const glm::vec4& colour)
{
    glm::vec3 corner[8];
    for (int c = 0; c < 8; ++c) {
        const glm::vec3 p((c & 1) ? node.max.x : node.min.x, (c & 2) ? node.max.y : node.min.y,
                          (c & 4) ? node.max.z : node.min.z);
        corner[c] = glm::vec3(world * glm::vec4(p, 1.0f));
    }
    // Corners are numbered by bits (x, y, z): an edge joins two corners one bit apart.
    for (int c = 0; c < 8; ++c)
        for (int bit : {1, 2, 4})
            if (!(c & bit)) {
                out.push_back({corner[c], colour});
                out.push_back({corner[c | bit], colour});
            }
}

} // namespace

glm::vec4 BvhBoxOverlay::depthColour(int depth)
{
    const double hue = std::fmod(0.08 + 0.618033988749895 * double(std::max(depth, 0)), 1.0);
    const QColor c = QColor::fromHsvF(float(hue), 0.75f, 1.0f);
    return {float(c.redF()), float(c.greenF()), float(c.blueF()), 1.0f};
}

BvhBoxOverlay BvhBoxOverlay::make(const BvhInspection& inspection, BvhBoxScope scope, NodeId selected, int minDepth,
                                  int maxDepth, std::size_t cap)
{
    BvhBoxOverlay out;
    const std::vector<PlacedTree> trees = treesInScope(inspection, scope, selected);
    minDepth = std::max(minDepth, 0);
    maxDepth = std::min(maxDepth, int(BvhInspection::kNotReached) - 1);
    if (maxDepth < minDepth)
        return out;
    // Boxes per level over all trees, to find the deepest level that still fits under the cap.
    std::vector<std::size_t> perLevel(std::size_t(maxDepth + 1), 0);
    for (const PlacedTree& tree : trees)
        for (std::uint8_t d : *tree.depths)
            if (d >= minDepth && d <= maxDepth)
                ++perLevel[d];
    std::size_t budget = cap;
    std::vector<std::size_t> allowed(perLevel.size(), 0); // boxes to draw at each level
    for (int d = minDepth; d <= maxDepth; ++d) {
        out.inRange += perLevel[std::size_t(d)];
        allowed[std::size_t(d)] = std::min(perLevel[std::size_t(d)], budget);
        budget -= allowed[std::size_t(d)];
    }
    out.drawn = cap - budget;
    out.lines.reserve(out.drawn * 24);
    for (const PlacedTree& tree : trees)
        for (std::size_t i = 0; i < tree.depths->size(); ++i) {
            const std::uint8_t d = (*tree.depths)[i];
            if (d < minDepth || d > maxDepth || allowed[d] == 0)
                continue;
            --allowed[d];
            appendBox(out.lines, tree.bvh->nodes[i], tree.world, depthColour(d));
        }
    return out;
}

} // namespace lucent
