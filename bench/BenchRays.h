#pragma once
// The two ray sets every tracer in the benchmark traces: primary rays of a pinhole camera that
// frames the scene's bounds from a fixed direction, and diffuse bounce rays from their hits.

#include "bvh/BvhTraversal.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lucent {

class BenchRays
{
public:
    /// The camera looks at the centre of [lo, hi] along -viewFrom (from above and in front,
    /// +Y up), 45 degrees vertical field of view, far enough back that the bounding sphere fits;
    /// side x side pixels, one ray through each pixel centre.
    static constexpr float viewFrom[3] = {1.0f, 1.0f, 1.0f};
    static constexpr float fovYDegrees = 45.0f;
    static std::vector<BvhRay> primary(const glm::vec3& lo, const glm::vec3& hi, int side);

    /// One cosine-distributed ray per primary hit, about the geometric normal facing the
    /// incoming ray, from the hit point moved `offset` along that normal (fixed seed: the same
    /// set every run). Primary misses give no bounce ray.
    static std::vector<BvhRay> diffuse(const std::vector<BvhRay>& primary, const std::vector<BvhHit>& hits,
                                       std::span<const BvhTriangle> triangles, float offset, std::uint32_t seed);

    /// What the camera and bounces are, for the report (`offset` in words: it is per scene).
    static std::string describe(int side, const char* offset, std::uint32_t seed);
};

} // namespace lucent
