#pragma once
// Runs every builder on one scene, in one process, on the same triangles and the same rays.

#include "BenchRecord.h"
#include "BenchScene.h"
#include "bvh/BvhBuilder.h"

#include <embree3/rtcore.h>

#include <vector>

namespace lucent {

struct BenchSettings
{
    int side = 512;           ///< primary rays: side x side
    int buildRepetitions = 3; ///< build time: best of
    int rayRepetitions = 3;   ///< rays per second: best of
    std::uint32_t seed = 1;   ///< diffuse directions
    /// Our builder's defaults; Embree gets the same leaf limit, SAH costs and split budget.
    BvhBuildOptions options{};
};

class BenchRunner
{
public:
    BenchRunner(RTCDevice device, const BenchSettings& settings) : device_(device), settings_(settings) {}
    /// Rows for lucent-fast, lucent-medium, lucent-high, embree-medium, embree-high.
    std::vector<BenchRecord> run(const BenchScene& scene) const;
    /// The offset of bounce ray origins along the normal: 1e-5 of the scene's diagonal.
    static float rayOffset(const BenchScene& scene);

private:
    RTCDevice device_;
    BenchSettings settings_;
};

} // namespace lucent
