// buildWideBvh: the binary tree collapsed into 4-wide nodes, leaves copied into triangle groups.
#include "WideBvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lucent {

namespace {

double halfArea(const shared::GpuBvhNode& n)
{
    const double x = double(n.max.x) - n.min.x, y = double(n.max.y) - n.min.y, z = double(n.max.z) - n.min.z;
    return x * y + y * z + z * x;
}

class WideBvhCollapser
{
public:
    WideBvhCollapser(const Bvh& bvh, std::span<const BvhTriangle> triangles, WideBvh& out)
        : bvh_(bvh), triangles_(triangles), out_(out)
    {
    }

    /// A wide node for the binary node `index` (a leaf becomes a node with one leaf child, so the
    /// root is always a node); returns its index.
    std::uint32_t node(std::uint32_t index, std::uint32_t depth)
    {
        out_.depth = std::max(out_.depth, depth);
        const std::uint32_t self = newNode();
        const shared::GpuBvhNode& n = bvh_.nodes[index];
        std::uint32_t children[4];
        int count = 0;
        if (n.triangleCount > 0) {
            children[count++] = index;
        } else {
            children[count++] = n.firstChildOrTriangle;
            children[count++] = n.firstChildOrTriangle + 1;
        }
        // Open the largest interior child until four: big boxes are the ones rays enter most.
        while (count < 4) {
            int best = -1;
            double bestArea = -1.0;
            for (int i = 0; i < count; ++i) {
                const shared::GpuBvhNode& c = bvh_.nodes[children[i]];
                if (c.triangleCount == 0 && halfArea(c) > bestArea) {
                    best = i;
                    bestArea = halfArea(c);
                }
            }
            if (best < 0)
                break;
            const std::uint32_t first = bvh_.nodes[children[best]].firstChildOrTriangle;
            children[best] = first;
            children[count++] = first + 1;
        }
        for (int i = 0; i < count; ++i) {
            const shared::GpuBvhNode& c = bvh_.nodes[children[i]];
            setBox(self, i, c.min, c.max);
            const std::uint32_t ref =
                c.triangleCount > 0
                    ? leaf(std::span(bvh_.triangleRefs).subspan(c.firstChildOrTriangle, c.triangleCount), c, depth + 1)
                    : node(children[i], depth + 1);
            out_.nodes[self].child[i] = ref; // by index: the recursion may have moved the array
        }
        return self;
    }

private:
    std::uint32_t newNode()
    {
        WideBvhNode n{};
        for (int lane = 0; lane < 4; ++lane)
            for (int axis = 0; axis < 3; ++axis) {
                n.bounds[axis][lane] = INFINITY;
                n.bounds[3 + axis][lane] = -INFINITY;
            }
        out_.nodes.push_back(n);
        return std::uint32_t(out_.nodes.size() - 1);
    }

    void setBox(std::uint32_t node, int lane, glm::vec3 min, glm::vec3 max)
    {
        for (int axis = 0; axis < 3; ++axis) {
            out_.nodes[node].bounds[axis][lane] = min[axis];
            out_.nodes[node].bounds[3 + axis][lane] = max[axis];
        }
    }

    /// The leaf reference for these triangle references; more than kMaxLeafGroups groups go
    /// under a node of their own whose children share the leaf's box.
    std::uint32_t leaf(std::span<const std::uint32_t> refs, const shared::GpuBvhNode& box, std::uint32_t depth)
    {
        const std::size_t groupCount = (refs.size() + 3) / 4;
        if (groupCount > WideBvh::kMaxLeafGroups) {
            out_.depth = std::max(out_.depth, depth);
            const std::uint32_t self = newNode();
            const std::size_t part = (groupCount + 3) / 4 * 4; // references per child, whole groups
            for (int i = 0; i < 4 && std::size_t(i) * part < refs.size(); ++i) {
                setBox(self, i, box.min, box.max);
                const std::size_t begin = std::size_t(i) * part;
                const std::uint32_t ref = leaf(refs.subspan(begin, std::min(part, refs.size() - begin)), box, depth + 1);
                out_.nodes[self].child[i] = ref;
            }
            return self;
        }
        const std::size_t first = out_.groups.size();
        if (first + groupCount > (WideBvh::kLeafBit >> WideBvh::kGroupShift))
            throw std::length_error("buildWideBvh: too many triangles for the leaf encoding");
        for (std::size_t g = 0; g < groupCount; ++g) {
            WideTriangleGroup group;
            for (auto& row : group.v)
                std::fill(std::begin(row), std::end(row), NAN);
            for (int lane = 0; lane < 4; ++lane) {
                const std::size_t k = g * 4 + std::size_t(lane);
                const std::uint32_t id = k < refs.size() ? refs[k] : ~0u;
                out_.triangle.push_back(id);
                if (id == ~0u)
                    continue;
                const float* p = &triangles_[id].v0.x;
                for (int c = 0; c < 9; ++c)
                    group.v[c][lane] = p[c];
            }
            out_.groups.push_back(group);
        }
        return WideBvh::kLeafBit | std::uint32_t(first) << WideBvh::kGroupShift | std::uint32_t(groupCount);
    }

    const Bvh& bvh_;
    std::span<const BvhTriangle> triangles_;
    WideBvh& out_;
};

} // namespace

WideBvh buildWideBvh(const Bvh& bvh, std::span<const BvhTriangle> triangles)
{
    WideBvh out;
    // An empty tree's root is interior with child index 0 (see buildBvh).
    if (bvh.nodes.empty() || (bvh.nodes[0].triangleCount == 0 && bvh.nodes[0].firstChildOrTriangle == 0))
        return out;
    out.nodes.reserve(bvh.nodes.size() / 3 + 1);
    out.groups.reserve(bvh.triangleRefs.size() / 2 + 1);
    out.triangle.reserve(bvh.triangleRefs.size() * 2 + 4);
    WideBvhCollapser(bvh, triangles, out).node(0, 0);
    if (out.depth > WideBvh::kMaxDepth)
        throw std::length_error("buildWideBvh: leaves too large for the traversal stack");
    return out;
}

} // namespace lucent
