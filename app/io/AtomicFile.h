#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace lucent {

/// Writes `data` to `path` through a temporary file in the same folder, flushed, then renamed
/// over the target: a crash or a full disk never leaves a half-written file under the name.
/// Returns an empty string on success, else the error.
std::string writeFileAtomically(const std::string& path, std::string_view data);

/// Several files that belong together (a .gltf, its .bin and images): each is written in full
/// to a temporary first; only when all succeeded are they renamed into place, main file last.
/// Destroying an uncommitted set removes its temporaries.
class StagedFiles
{
public:
    ~StagedFiles();
    /// Returns an empty string on success, else the error (nothing is renamed then).
    std::string stage(const std::string& path, std::string_view data);
    std::string commit();

private:
    std::vector<std::pair<std::string, std::string>> m_staged; // temporary, final
};

} // namespace lucent
