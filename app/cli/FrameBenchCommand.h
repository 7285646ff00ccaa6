#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent bench frame [SCENE] [--size WxH] [--frames N] [--warmup N] [--vxgi] [--bloom]
/// [--shadows on|off] [--json FILE]`: one frame's passes timed (Renderer::passTimings) through
/// the camera `lucent render` picks. N frames pipelined as the editor draws them give each
/// pass's GPU time (timer queries, read back synchronously here) and the frame's wall and CPU
/// time; N more with every pass run to its end alone give each pass's finished wall time, the
/// cost that counts on a software rasterizer, whose queries can miss a draw's deferred rasterization.
int runFrameBenchCommand(const std::vector<std::string>& args);
} // namespace lucent
