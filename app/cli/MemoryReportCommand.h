#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent info --memory [SCENE] [--json] [--width W --height H] [--grid N] [--pt]`: renders one
/// VXGI frame (ray-traced shadows, so the shadow BVH is built too) on a headless context and
/// prints what each subsystem allocated, CPU and GPU side, and the voxel grid's cost by grid
/// resolution. `args` are info's arguments without --memory.
int runMemoryReportCommand(const std::vector<std::string>& args);
} // namespace lucent
