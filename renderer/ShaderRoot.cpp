#include "ShaderRoot.h"

#include <cstdlib>

namespace lucent {

std::filesystem::path findShaderRoot(const std::filesystem::path& exeDir)
{
    namespace fs = std::filesystem;
    if (const char* env = std::getenv("LUCENT_SHADER_DIR"); env && *env)
        return env;
    fs::path dir = exeDir;
    std::error_code ec;
    if (dir.empty())
        dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
    if (!dir.empty()) {
        for (fs::path p : {dir / "../share/lucent/shaders", dir / "shaders"})
            if (fs::exists(p / "forward.frag"))
                return fs::weakly_canonical(p);
    }
    return LUCENT_SOURCE_SHADER_DIR;
}

} // namespace lucent
