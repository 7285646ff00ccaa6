#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent bench load [SCENE] [--repeat N] [--json]`: what loading a scene costs in time and
/// memory (the built-in scene when none is given).
int runBenchCommand(const std::vector<std::string>& args);
} // namespace lucent
