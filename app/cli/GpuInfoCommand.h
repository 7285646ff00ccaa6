#pragma once
#include <string>
#include <vector>

namespace lucent {

/// `lucent info --gpu [SCENE] [--json]`: the GL this machine renders with (version, renderer,
/// vendor), every raster effect with its state (the scene's saved render settings, or the
/// defaults) and every optional extension path with whether it is active, absent (and what
/// runs instead) or unused (RenderFeatures). Exit 0, 1 when no GL context can be made or the
/// scene cannot be read, 2 on bad arguments.
int runGpuInfoCommand(const std::vector<std::string>& args);

} // namespace lucent
