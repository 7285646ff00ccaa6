#pragma once
// One entry point for opening any scene file: glTF through tinygltf, everything else Assimp reads.
#include "GltfImporter.h"

namespace lucent {

class SceneImporter
{
public:
    static ImportResult load(const std::string& path, ImageDecoding images = ImageDecoding::Now);
    /// File dialog filter: glTF first, then every extension Assimp reads.
    static std::string fileFilter();
};

} // namespace lucent
