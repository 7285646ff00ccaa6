#pragma once
// Procedural triangle meshes for the built-in scene and the tests: unit shapes with normals,
// UVs and tangents, counter-clockwise front faces.
#include "Scene.h"

namespace lucent::shapes {

/// Axis-aligned box centred on the origin with the given full extents.
Primitive box(glm::vec3 size);
/// UV sphere centred on the origin.
Primitive sphere(float radius, int segments, int rings);
/// A quad in the XZ plane facing +Y, `size` wide, UVs repeating `uvRepeat` times.
Primitive plane(glm::vec2 size, float uvRepeat = 1.0f);

} // namespace lucent::shapes
