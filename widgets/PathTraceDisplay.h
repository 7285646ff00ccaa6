#pragma once
// Float images of the path tracer as something to look at: radiance through the rasterizer's
// display transform (exposure, Narkowicz's ACES fit, sRGB; as shaders/tonemap.frag), albedo in
// sRGB, normals as 0.5 + 0.5 n, depth as grey (near bright, far dark, nothing black).

#include <QImage>

#include <vector>

namespace lucent {

enum class PathTraceLayer { Radiance, Albedo, Normal, Depth };

/// `data`: interleaved RGB floats (Depth: one float per pixel), rows top-down.
QImage pathTraceDisplayImage(const std::vector<float>& data, int width, int height, PathTraceLayer layer,
                             float exposure = 1.0f);

} // namespace lucent
