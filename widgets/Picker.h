#pragma once
// Click selection on the CPU: the ray against every triangle of the RenderScene's instances,
// each primitive's object-space box tested first so most triangles are never touched.

#include "Ray.h"
#include "scene/RenderScene.h"

#include <cstdint>
#include <limits>

namespace lucent {

struct PickHit
{
    std::uint64_t node = 0; ///< 0: nothing hit
    float distance = std::numeric_limits<float>::infinity();
    bool hit() const { return node != 0; }
};

class Picker
{
public:
    /// Nearest triangle along the ray (either side faces count: a click selects what it shows).
    static PickHit pick(const RenderScene& scene, const Ray& ray);
};

} // namespace lucent
