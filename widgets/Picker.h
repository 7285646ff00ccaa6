#pragma once
// Click selection on the CPU: the ray against every triangle of the RenderScene's instances,
// each primitive's object-space box tested first so most triangles are never touched.

#include "Ray.h"
#include "scene/RenderScene.h"

#include <cstdint>
#include <limits>

namespace lucent {

class SceneBvh;

struct PickHit
{
    std::uint64_t node = 0; ///< 0: nothing hit
    float distance = std::numeric_limits<float>::infinity();
    bool hit() const { return node != 0; }
};

class Picker
{
public:
    /// Nearest triangle along the ray (either side faces count: a click selects what it shows),
    /// every triangle tested: the reference the BVH pick is held to.
    static PickHit pick(const RenderScene& scene, const Ray& ray);
    /// The same through the scene's BVH (built from `scene`).
    static PickHit pick(const SceneBvh& bvh, const RenderScene& scene, const Ray& ray);
};

} // namespace lucent
