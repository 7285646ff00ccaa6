#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent bench stability [--case ID...] [--markdown FILE] [--json FILE] [--images DIR] [--list]`: the stability
/// suite (renderer/stability): scenes built to break each method, a number per method and its
/// bound. Prints a table per case; --markdown writes the report docs/STABILITY.md is; --images
/// writes every image the cases render, as PNG. Exit status
/// 0 when every bound holds, 1 when one fails, 2 for a usage error.
int runStabilityCommand(const std::vector<std::string>& args);
} // namespace lucent
