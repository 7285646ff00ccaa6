#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent bench raster [SCENE] [--width W --height H] [--frames N] [--json]`: the rasterizer's
/// frame time, GPU-finished, for the ways a frame can be drawn (frustum culling on and off,
/// shadow maps cached or redrawn each frame, ray-traced shadows, VXGI), each as the ratio to the
/// default, with the camera turning once round the scene's centre so culling sees every side.
int runRasterBenchCommand(const std::vector<std::string>& args);
} // namespace lucent
