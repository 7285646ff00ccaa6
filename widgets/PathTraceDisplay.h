#pragma once
// Float images of the path tracer as something to look at: radiance through the rasterizer's
// display transform (exposure, then ACES and sRGB or AgX; as shaders/tonemap.frag), albedo in
// sRGB, normals as 0.5 + 0.5 n, depth as grey (near bright, far dark, nothing black), traversal
// heat (BVH nodes per camera ray) through a colour ramp from dark blue over magenta and orange
// to pale yellow, whose brightness rises with the count so it reads in grey too.

#include "RenderSettings.h"

#include <QImage>

#include <vector>

namespace lucent {

enum class PathTraceLayer { Radiance, Albedo, Normal, Depth, Heat };

/// Where the heat ramp ends: the 99th percentile of the nodes per pixel (a few grazing rays
/// would otherwise squeeze every other pixel into the dark end), at least 1. `heat` holds
/// nodes and triangles per pixel, as Film::heatImage.
float pathTraceHeatScale(const std::vector<float>& heat);
/// The ramp at t in [0, 1], sRGB.
QRgb pathTraceHeatColour(float t);

/// `data`: interleaved RGB floats (Depth: one float per pixel; Heat: nodes and triangles, of
/// which the nodes are shown, 0 to pathTraceHeatScale), rows top-down.
QImage pathTraceDisplayImage(const std::vector<float>& data, int width, int height, PathTraceLayer layer,
                             float exposure = 1.0f, Tonemapper tonemapper = Tonemapper::Aces);

} // namespace lucent
