#pragma once
// Axis-aligned world bounds of render instances: what F frames and where orbiting pivots.

#include "scene/RenderScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <unordered_set>

namespace lucent {

struct Aabb
{
    glm::vec3 lo{std::numeric_limits<float>::max()};
    glm::vec3 hi{-std::numeric_limits<float>::max()};

    bool valid() const { return lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z; }
    void extend(const glm::vec3& p);
    glm::vec3 center() const { return (lo + hi) * 0.5f; }
    /// Radius of the bounding sphere around center().
    float radius() const { return glm::length(hi - lo) * 0.5f; }

    /// Bounds of the instances whose node is in `nodes`; invalid when none has geometry.
    static Aabb ofNodes(const RenderScene& scene, const std::unordered_set<std::uint64_t>& nodes);
    static Aabb ofScene(const RenderScene& scene);
};

} // namespace lucent
