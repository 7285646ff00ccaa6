#include "SceneFileAccess.h"

#include <tiny_gltf.h>

#include <fstream>

namespace lucent {

namespace fs = std::filesystem;

SceneFileAccess::SceneFileAccess(const fs::path& folder)
{
    // A file named without a folder ("scene.gltf") lives in the current directory.
    std::error_code ec;
    const fs::path absolute = fs::absolute(folder.empty() ? fs::path(".") : folder, ec);
    m_root = ec ? folder : fs::weakly_canonical(absolute, ec);
    if (ec)
        m_root = absolute;
}

bool SceneFileAccess::allows(const std::string& path) const
{
    if (path.rfind("file:", 0) == 0) {
        m_refused.push_back(path);
        return false;
    }
    std::error_code ec;
    const fs::path absolute = path.empty() ? fs::path() : fs::absolute(path, ec);
    fs::path resolved = ec || absolute.empty() ? fs::path() : fs::weakly_canonical(absolute, ec);
    if (ec || resolved.empty()) {
        m_refused.push_back(path);
        return false;
    }
    auto rel = resolved.lexically_relative(m_root);
    bool inside = !rel.empty() && *rel.begin() != ".." && !rel.is_absolute();
    if (!inside)
        m_refused.push_back(path);
    return inside;
}

tinygltf::FsCallbacks SceneFileAccess::callbacks()
{
    tinygltf::FsCallbacks cb{};
    cb.user_data = this;
    cb.FileExists = [](const std::string& path, void* self) {
        auto* access = static_cast<SceneFileAccess*>(self);
        std::error_code ec;
        return access->allows(path) && fs::is_regular_file(path, ec);
    };
    // No expansion: "~" and "$HOME" in a URI are plain characters, never the user's home.
    cb.ExpandFilePath = [](const std::string& path, void*) { return path; };
    cb.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& path,
                          void* self) {
        auto* access = static_cast<SceneFileAccess*>(self);
        if (!access->allows(path)) {
            if (err)
                *err += "refused to read \"" + path + "\": outside the scene's folder\n";
            return false;
        }
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            if (err)
                *err += "cannot open \"" + path + "\"\n";
            return false;
        }
        in.seekg(0, std::ios::end);
        auto size = in.tellg();
        in.seekg(0);
        if (size < 0) {
            if (err)
                *err += "cannot read \"" + path + "\"\n";
            return false;
        }
        out->resize(std::size_t(size));
        in.read(reinterpret_cast<char*>(out->data()), size);
        return bool(in);
    };
    // Saving goes through GltfExporter and writeFileAtomically, never through tinygltf.
    cb.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
        if (err)
            *err = "writing through the loader is disabled";
        return false;
    };
    return cb;
}

} // namespace lucent
