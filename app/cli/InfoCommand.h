#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent info SCENE [--json]`
int runInfoCommand(const std::vector<std::string>& args);
} // namespace lucent
