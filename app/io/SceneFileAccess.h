#pragma once
// File access for tinygltf confined to one folder: a URI may not reach outside the scene's
// folder (no "../", no absolute paths, no file:// tricks, no shell-style expansion).

#include <filesystem>
#include <string>
#include <vector>

namespace tinygltf {
struct FsCallbacks;
}

namespace lucent {

class SceneFileAccess
{
public:
    explicit SceneFileAccess(const std::filesystem::path& folder);
    /// Callbacks for tinygltf::TinyGLTF::SetFsCallbacks; this object must outlive the load.
    tinygltf::FsCallbacks callbacks();
    /// True when `path` resolves (symlinks included) to a file inside the folder.
    bool allows(const std::string& path) const;
    /// Paths refused so far, for the warnings list.
    const std::vector<std::string>& refused() const { return m_refused; }

private:
    std::filesystem::path m_root;
    mutable std::vector<std::string> m_refused;
};

} // namespace lucent
