#include "ConfinedIOSystem.h"

#include <cstring>

namespace lucent {

ConfinedIOSystem::ConfinedIOSystem(const std::filesystem::path& folder, std::string mainFile)
    : m_access(folder), m_mainFile(std::move(mainFile))
{
}

bool ConfinedIOSystem::allowed(const char* file) const
{
    return file && (m_mainFile == file || m_access.allows(file));
}

bool ConfinedIOSystem::Exists(const char* file) const
{
    return allowed(file) && Assimp::DefaultIOSystem::Exists(file);
}

Assimp::IOStream* ConfinedIOSystem::Open(const char* file, const char* mode)
{
    // Read only: an importer has no business writing.
    if (!mode || std::strchr(mode, 'w') || std::strchr(mode, 'a') || !allowed(file))
        return nullptr;
    return Assimp::DefaultIOSystem::Open(file, mode);
}

} // namespace lucent
