#pragma once
#include <string>
#include <vector>

namespace lucent {
/// `lucent video SCENE -o OUT [--fps F] [--method raster|vxgi|pt] [--spp N] [--denoise]
/// [--width W --height H] [--frames A:B] [--animation N] [--camera NAME] [--crf Q]`: the scene's
/// animation rendered frame by frame into an H.264 MP4, or, when OUT is a folder, into
/// frame_00000.png... numbered by absolute frame; `lucent video --from-frames DIR -o OUT.mp4
/// [--fps F]` assembles such a folder. Frames render independently, so ranges can be spread over
/// machines and assembled after.
int runVideoCommand(const std::vector<std::string>& args);
} // namespace lucent
