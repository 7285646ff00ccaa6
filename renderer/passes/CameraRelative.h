#pragma once
// A view-projection (or a shadow map's) times a translation to `origin`, in double: it takes
// positions relative to that origin (the camera), small numbers that keep their precision far
// from the world's origin, where the float product would round away the big translations that
// cancel. Every pass that reconstructs or projects positions from the depth buffer uses it.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

namespace lucent {

inline glm::dmat4 relativeTo(const glm::mat4& viewProj, const glm::vec3& origin)
{
    return glm::dmat4(viewProj) * glm::translate(glm::dmat4(1.0), glm::dvec3(origin));
}

} // namespace lucent
