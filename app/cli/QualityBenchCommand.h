#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent bench quality [SCENE...] [--json FILE] [--camera NAME] [--width W --height H]
/// [--reference-spp N] [--reference-backend auto|gpu|cpu] [--cpu-max-spp N] [--cache DIR] [--quick]`
/// (auto, the default: the CPU path tracer for the reference on a software GL such as llvmpipe,
/// where it is about 6x faster, else the GPU one; both give the same image):
/// speed against accuracy (#8). Per scene (the built-in one when none is given), seen through
/// the camera --camera names (else the scene's first, else a framing of it), a converged
/// path-traced reference, cached as a float EXR under a hash of what it depends on (the camera
/// included), then every method at every setting (raster direct light, VXGI at grid
/// 64/128/256/384, path tracing at 1-256 spp on the GPU and up to 16 spp on the CPU, path tracing
/// denoised at 1/4/16 spp), each timed (the render alone, GPU finished) and compared with the
/// reference (RMSE, relative MSE, SSIM, FLIP): a table on stdout and, with --json, the
/// QualityRecord list (QualityJson.h). On stderr a line "progress N/M METHOD SETTING BACKEND"
/// as each row is done, for the editor's Charts dock (QualityBenchJob), which runs it as a child.
int runQualityBenchCommand(const std::vector<std::string>& args);
} // namespace lucent
