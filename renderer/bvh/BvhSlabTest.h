#pragma once
// The ray/box slab test of the binary traversals (a BLAS in BvhTraversal, the TLAS in SceneBvh),
// robust in the manner of Ize 2013 ("Robust BVH Ray Traversal"): the far distance is widened by
// 1 + 2 gamma(3) so rounding never culls a box the exact ray enters, and a NaN slab (a ray lying
// in a box face, parallel to it: 0 * inf) is ignored, which counts the ray as inside that slab.

#include "Bvh.h"

#include <glm/glm.hpp>

#include <cmath>

namespace lucent {

constexpr float kBvhFarScale = 1.0f + 4.0f * 0x1.0p-24f;

/// Per-ray constants of the slab test.
struct BvhBoxRay
{
    glm::vec3 origin;
    glm::vec3 invDir; ///< +-inf on zero components
    bool negative[3];
    float tMin;
};

inline BvhBoxRay makeBoxRay(const glm::vec3& origin, const glm::vec3& direction, float tMin)
{
    BvhBoxRay r;
    r.origin = origin;
    r.invDir = 1.0f / direction;
    for (int a = 0; a < 3; ++a)
        r.negative[a] = std::signbit(r.invDir[a]);
    r.tMin = tMin;
    return r;
}

/// Minimum and maximum that return the second argument when the first (the slab) is NaN.
inline float bvhMinFirst(float slab, float acc) { return slab < acc ? slab : acc; }
inline float bvhMaxFirst(float slab, float acc) { return slab > acc ? slab : acc; }

/// Entry distance into the node's box within [tMin, tMax], or INFINITY when the ray misses it.
inline float enterBox(const shared::GpuBvhNode& n, const BvhBoxRay& r, float tMax)
{
    const float nx = r.negative[0] ? n.max.x : n.min.x, fx = r.negative[0] ? n.min.x : n.max.x;
    const float ny = r.negative[1] ? n.max.y : n.min.y, fy = r.negative[1] ? n.min.y : n.max.y;
    const float nz = r.negative[2] ? n.max.z : n.min.z, fz = r.negative[2] ? n.min.z : n.max.z;
    float tNear = bvhMaxFirst((nx - r.origin.x) * r.invDir.x, r.tMin);
    tNear = bvhMaxFirst((ny - r.origin.y) * r.invDir.y, tNear);
    tNear = bvhMaxFirst((nz - r.origin.z) * r.invDir.z, tNear);
    float tFar = bvhMinFirst((fx - r.origin.x) * r.invDir.x, tMax);
    tFar = bvhMinFirst((fy - r.origin.y) * r.invDir.y, tFar);
    tFar = bvhMinFirst((fz - r.origin.z) * r.invDir.z, tFar);
    return tNear <= tFar * kBvhFarScale ? tNear : INFINITY;
}

} // namespace lucent
