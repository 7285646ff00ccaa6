#pragma once
// Scene to glTF 2.0. `.glb` embeds buffers and images; `.gltf` writes a .bin and the images
// beside it. Every file is written atomically (temporary name, then rename).

#include "document/Scene.h"

#include <string>

namespace lucent {

class GltfExporter
{
public:
    /// Returns an empty string on success, else the error; the target is untouched on error.
    static std::string save(const Scene& scene, const std::string& path);
};

} // namespace lucent
