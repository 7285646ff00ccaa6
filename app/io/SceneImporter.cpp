#include "SceneImporter.h"

#include "AssimpImporter.h"

#include <assimp/Importer.hpp>

#include <algorithm>
#include <filesystem>

namespace lucent {

ImportResult SceneImporter::load(const std::string& path, ImageDecoding images)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".gltf" || ext == ".glb" || !AssimpImporter::canRead(path))
        return GltfImporter::load(path, images); // unknown extensions get the glTF reader's clear error
    return AssimpImporter::load(path, images);
}

std::string SceneImporter::fileFilter()
{
    Assimp::Importer importer;
    std::string list;
    importer.GetExtensionList(list); // "*.3ds;*.obj;..."
    std::replace(list.begin(), list.end(), ';', ' ');
    return "glTF scenes (*.gltf *.glb);;Other 3D formats (" + list + ")";
}

} // namespace lucent
