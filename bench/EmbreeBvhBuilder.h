#pragma once
// Embree's BVH builder (rtcBuildBVH) writing our GpuBvhNode layout through its node callbacks,
// so BvhStatistics measures Embree's trees with the formula it uses for ours and our traversal
// can trace them.

#include "bvh/Bvh.h"

#include <embree3/rtcore.h>

#include <span>

namespace lucent {

struct EmbreeBuildSettings
{
    RTCBuildQuality quality = RTC_BUILD_QUALITY_HIGH;
    std::uint32_t maxLeafTriangles = 8;
    float traversalCost = 1.0f;
    float triangleCost = 1.0f;
    /// HIGH only: extra references spatial splits may create, as a fraction of the triangles
    /// (Embree's split budget is the primitive array's spare capacity).
    float splitBudget = 0.3f;
};

class EmbreeBvhBuilder
{
public:
    explicit EmbreeBvhBuilder(RTCDevice device) : device_(device) {}

    /// Triangles with a non-finite vertex are left out, as our builder does. `milliseconds`
    /// gets the time of rtcBuildBVH plus the copy into the GpuBvhNode layout (not the set-up of
    /// the primitive array, which our builder's time includes: it is a few percent at most).
    Bvh build(std::span<const BvhTriangle> triangles, const EmbreeBuildSettings& settings,
              double* milliseconds) const;

private:
    RTCDevice device_;
};

} // namespace lucent
