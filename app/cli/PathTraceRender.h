#pragma once
// `lucent render --method pt [--backend cpu|gpu]`: the CPU or the GPU path tracer run headless for a sample count or a time
// budget, written as linear EXR (with AOV channels) or a tonemapped display image.

#include "HeadlessRender.h"

#include <string>

namespace lucent {

/// Returns an empty string on success, else the error. Prints the sample rate on stdout.
std::string renderPathTracedToFile(const Scene& scene, const HeadlessRenderRequest& request);

} // namespace lucent
