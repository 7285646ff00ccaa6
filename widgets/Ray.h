#pragma once
#include <glm/glm.hpp>

namespace lucent {

/// A world-space ray; `direction` is unit length.
struct Ray
{
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    glm::vec3 at(float t) const { return origin + direction * t; }
};

} // namespace lucent
