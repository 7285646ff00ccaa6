#pragma once
#include <filesystem>

namespace lucent {

/// Where the GLSL files are: $LUCENT_SHADER_DIR, else <exeDir>/../share/lucent/shaders (an
/// install), else <exeDir>/shaders, else the source tree the binary was built from.
std::filesystem::path findShaderRoot(const std::filesystem::path& exeDir = {});

} // namespace lucent
