#pragma once
// One benchmark scene: a glTF (or any file the importer reads) flattened to world-space
// triangles, the way the renderer sees it, optionally rotated about Y.

#include "bvh/Bvh.h"

#include <string>
#include <vector>

namespace lucent {

struct BenchScene
{
    std::string name;                     ///< file name, with the spec's suffix (e.g. "sponza.gltf@rotY45")
    std::vector<BvhTriangle> triangles;   ///< every instance's triangles in world space
    glm::vec3 lo{0.0f}, hi{0.0f};         ///< bounds of the finite vertices

    /// SPEC is PATH, PATH@rotYDEG (the scene rotated DEG degrees about the world Y axis through
    /// the origin, e.g. sponza.gltf@rotY45), or :default (the built-in scene). False with `error`
    /// set when the file does not load or the spec is malformed.
    static bool load(const std::string& spec, BenchScene* out, std::string* error);
};

} // namespace lucent
