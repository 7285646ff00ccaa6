#pragma once
// OBJ, FBX, PLY, DAE, 3DS, STL and the other formats Assimp reads, into the same Scene the glTF
// importer produces (so the result saves as glTF). Reads stay inside the file's folder.
#include "GltfImporter.h"

namespace lucent {

class AssimpImporter
{
public:
    static ImportResult load(const std::string& path, ImageDecoding images = ImageDecoding::Now);
    /// True when Assimp has a reader for the file's extension.
    static bool canRead(const std::string& path);
};

} // namespace lucent
