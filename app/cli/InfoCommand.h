#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent info SCENE [--json]`; with --memory, MemoryReportCommand's report.
int runInfoCommand(const std::vector<std::string>& args);
} // namespace lucent
