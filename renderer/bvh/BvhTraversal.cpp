#include "BvhTraversal.h"

#include "BvhSlabTest.h"
#include "RayTriangle.h"

namespace lucent {

namespace {
bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct TraversalRay : BvhBoxRay
{
    WatertightRay watertight;
};

TraversalRay prepare(const BvhRay& ray)
{
    TraversalRay r;
    static_cast<BvhBoxRay&>(r) = makeBoxRay(ray.origin, ray.direction, ray.tMin);
    r.watertight = makeWatertightRay(ray.origin, ray.direction);
    return r;
}

/// Counting: `stats` is non-null and every node entered and triangle tested is added to it;
/// without, the counters are compiled out.
template <bool AnyHit, bool Counting = false>
bool traverse(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit,
              BvhTraversalStats* stats = nullptr)
{
    // An empty tree's root is interior with child index 0 (see buildBvh); non-finite rays would
    // enter every box (NaN slabs are ignored) and can hit nothing.
    if (bvh.nodes.empty() || (bvh.nodes[0].triangleCount == 0 && bvh.nodes[0].firstChildOrTriangle == 0))
        return false;
    if (!finite(ray.origin) || !finite(ray.direction) || std::isnan(ray.tMin))
        return false;
    const TraversalRay r = prepare(ray);
    const shared::GpuBvhNode* nodes = bvh.nodes.data();
    const std::uint32_t* refs = bvh.triangleRefs.data();
    const BvhTriangle* tris = triangles.data();
    float tMax = AnyHit ? ray.tMax : std::fmin(ray.tMax, hit.t);
    if (enterBox(nodes[0], r, tMax) == INFINITY)
        return false;

    struct Entry
    {
        std::uint32_t node;
        float t;
    };
    Entry stack[Bvh::maxDepth];
    int top = 0;
    std::uint32_t index = 0;
    bool found = false;
    for (;;) {
        const shared::GpuBvhNode& n = nodes[index];
        if constexpr (Counting)
            ++stats->nodes;
        if (n.triangleCount > 0) {
            const std::uint32_t end = n.firstChildOrTriangle + n.triangleCount;
            if constexpr (Counting)
                stats->triangles += n.triangleCount;
            for (std::uint32_t i = n.firstChildOrTriangle; i < end; ++i) {
                const std::uint32_t id = refs[i];
                float t, u, v;
                if (intersectWatertight(r.watertight, tris[id], r.tMin, tMax, t, u, v)) {
                    if constexpr (AnyHit)
                        return true;
                    tMax = t;
                    hit.t = t;
                    hit.u = u;
                    hit.v = v;
                    hit.triangle = id;
                    found = true;
                }
            }
        } else {
            const std::uint32_t c = n.firstChildOrTriangle;
            float d0 = enterBox(nodes[c], r, tMax), d1 = enterBox(nodes[c + 1], r, tMax);
            std::uint32_t near = c, far = c + 1;
            if (d1 < d0) {
                std::swap(d0, d1);
                std::swap(near, far);
            }
            if (d0 != INFINITY) {
                if (d1 != INFINITY)
                    stack[top++] = {far, d1};
                index = near;
                continue;
            }
        }
        // Pop the nearest pending subtree that can still hold a closer hit.
        for (;;) {
            if (top == 0)
                return found;
            const Entry& e = stack[--top];
            if (AnyHit || e.t <= tMax * kBvhFarScale) {
                index = e.node;
                break;
            }
        }
    }
}
} // namespace

bool intersectClosest(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit)
{
    return traverse<false>(bvh, triangles, ray, hit);
}

bool intersectClosest(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit,
                      BvhTraversalStats& stats)
{
    return traverse<false, true>(bvh, triangles, ray, hit, &stats);
}

bool intersectAny(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray)
{
    BvhHit unused;
    return traverse<true>(bvh, triangles, ray, unused);
}

bool intersectBruteForce(std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit)
{
    const WatertightRay r = makeWatertightRay(ray.origin, ray.direction);
    float tMax = std::fmin(ray.tMax, hit.t);
    bool found = false;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        float t, u, v;
        if (intersectWatertight(r, triangles[i], ray.tMin, tMax, t, u, v)) {
            tMax = t;
            hit.t = t;
            hit.u = u;
            hit.v = v;
            hit.triangle = std::uint32_t(i);
            found = true;
        }
    }
    return found;
}

} // namespace lucent
