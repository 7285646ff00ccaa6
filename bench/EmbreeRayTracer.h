#pragma once
// Embree's own ray tracing (rtcIntersect1) on an Embree scene of the same triangles: the peer
// our traversal's rays per second are measured against.

#include "bvh/BvhTraversal.h"

#include <embree3/rtcore.h>

#include <span>
#include <vector>

namespace lucent {

class EmbreeRayTracer
{
public:
    /// One RTC_GEOMETRY_TYPE_TRIANGLE geometry (three vertices per triangle, primID = triangle
    /// index; non-finite triangles left out), RTC_SCENE_FLAG_NONE, committed at `quality`.
    EmbreeRayTracer(RTCDevice device, std::span<const BvhTriangle> triangles, RTCBuildQuality quality);
    ~EmbreeRayTracer();
    EmbreeRayTracer(const EmbreeRayTracer&) = delete;
    EmbreeRayTracer& operator=(const EmbreeRayTracer&) = delete;

    /// rtcCommitScene's time: Embree building its own (wide) BVH.
    double commitMilliseconds() const { return commitMs_; }
    /// Closest hit of one ray, as our traversal reports it (t, barycentrics of v1 and v2, index).
    bool intersect(const BvhRay& ray, BvhHit& hit) const;

private:
    RTCScene scene_ = nullptr;
    std::vector<std::uint32_t> keptTriangles_; ///< primID -> triangle index
    double commitMs_ = 0.0;
};

} // namespace lucent
