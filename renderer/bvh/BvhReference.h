#pragma once
// What the builders sort: a box around one triangle, or around the part of it that pre-splitting
// assigned to this reference.

#include <glm/glm.hpp>

#include <cstdint>

namespace lucent {

struct BvhReference
{
    glm::vec3 min;
    std::uint32_t triangle;
    glm::vec3 max;
    std::uint32_t unused = 0;

    glm::vec3 centroid() const { return min * 0.5f + max * 0.5f; } // halves first: no overflow
};

} // namespace lucent
