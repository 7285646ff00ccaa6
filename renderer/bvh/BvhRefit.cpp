#include "BvhRefit.h"

#include <cfloat>
#include <cmath>

namespace lucent {

namespace {
bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
} // namespace

void refitBvh(Bvh& bvh, std::span<const BvhTriangle> triangles)
{
    if (bvhIsEmpty(bvh))
        return;
    // compact() places every child pair after its parent, so walking the array backwards meets
    // both children of a node before the node itself.
    shared::GpuBvhNode* nodes = bvh.nodes.data();
    for (std::size_t i = bvh.nodes.size(); i-- > 0;) {
        if (i == 1)
            continue; // padding
        shared::GpuBvhNode& n = nodes[i];
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        if (n.triangleCount > 0) {
            const std::uint32_t* ref = bvh.triangleRefs.data() + n.firstChildOrTriangle;
            for (std::uint32_t k = 0; k < n.triangleCount; ++k) {
                const BvhTriangle& t = triangles[ref[k]];
                if (!finite(t.v0) || !finite(t.v1) || !finite(t.v2))
                    continue;
                lo = glm::min(glm::min(lo, t.v0), glm::min(t.v1, t.v2));
                hi = glm::max(glm::max(hi, t.v0), glm::max(t.v1, t.v2));
            }
        } else {
            const shared::GpuBvhNode& a = nodes[n.firstChildOrTriangle];
            const shared::GpuBvhNode& b = nodes[n.firstChildOrTriangle + 1];
            lo = glm::min(a.min, b.min);
            hi = glm::max(a.max, b.max);
        }
        n.min = lo;
        n.max = hi;
    }
}

std::vector<std::uint32_t> bvhParents(const Bvh& bvh)
{
    std::vector<std::uint32_t> parents(bvh.nodes.size(), ~0u);
    if (bvhIsEmpty(bvh))
        return parents;
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const shared::GpuBvhNode& n = bvh.nodes[i];
        if (i == 1 || n.triangleCount > 0)
            continue;
        parents[n.firstChildOrTriangle] = std::uint32_t(i);
        parents[n.firstChildOrTriangle + 1] = std::uint32_t(i);
    }
    return parents;
}

} // namespace lucent
