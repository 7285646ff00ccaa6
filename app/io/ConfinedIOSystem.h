#pragma once
// Assimp file access confined to the scene's folder, like SceneFileAccess for tinygltf: an OBJ's
// mtllib or a texture path may not reach outside it.
#include "SceneFileAccess.h"

#include <assimp/DefaultIOSystem.h>

namespace lucent {

class ConfinedIOSystem : public Assimp::DefaultIOSystem
{
public:
    /// `mainFile` is the file the user opened: always readable, wherever it is.
    ConfinedIOSystem(const std::filesystem::path& folder, std::string mainFile);
    bool Exists(const char* file) const override;
    Assimp::IOStream* Open(const char* file, const char* mode = "rb") override;
    const std::vector<std::string>& refused() const { return m_access.refused(); }

private:
    bool allowed(const char* file) const;
    SceneFileAccess m_access;
    std::string m_mainFile;
};

} // namespace lucent
