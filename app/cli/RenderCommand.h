#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent render [SCENE] -o FILE [--width W --height H] [--camera NAME]`
int runRenderCommand(const std::vector<std::string>& args);
} // namespace lucent
