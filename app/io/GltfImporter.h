#pragma once
// glTF 2.0 (.gltf/.glb) to Scene, through tinygltf with our own file callbacks: no URI may
// resolve outside the scene's folder. Errors come back as text; nothing throws past here.

#include "SceneImages.h"
#include "document/Scene.h"

#include <string>
#include <vector>

namespace lucent {

struct ImportResult
{
    bool ok = false;
    Scene scene;
    std::string error;                 ///< set when !ok
    std::vector<std::string> warnings; ///< non-fatal: missing textures, skipped primitives
};

class GltfImporter
{
public:
    /// With ImageDecoding::Deferred, images keep only their encoded bytes (SceneImages decodes them).
    static ImportResult load(const std::string& path, ImageDecoding images = ImageDecoding::Now);
    /// Extensions the importer interprets; a file requiring any other is refused.
    static const std::vector<std::string>& supportedExtensions();
};

} // namespace lucent
