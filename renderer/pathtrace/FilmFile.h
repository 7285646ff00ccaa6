#pragma once
// Writes a Film: EXR holds the linear radiance (exposure 1, no tonemapping) as R, G, B with the
// denoiser's auxiliary images as extra channels (albedo.R/G/B, normal.X/Y/Z, depth.Z) and, for
// a film with traversal heat, heat.nodes and heat.triangles (means per camera sample); other
// formats get the rasterizer's display transform (ACES fit, then sRGB).

#include "Film.h"
#include "RenderSettings.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lucent {

/// Throws std::runtime_error when the file cannot be written. `beauty` (interleaved RGB, the
/// film's size), when given, is written as the image instead of the film's radiance (a denoised
/// image); the EXR then keeps the film's own radiance as noisy.R/G/B.
void writeFilmExr(const std::string& path, const Film& film, bool withAovs = true,
                  const std::vector<float>* beauty = nullptr);
void writeFilmDisplay(const std::string& path, const Film& film, float exposure = 1.0f,
                      const std::vector<float>* beauty = nullptr, Tonemapper tonemapper = Tonemapper::Aces);
/// The display transform of shaders/tonemap.frag: RGBA8, rows top-down.
std::vector<std::uint8_t> tonemapFilm(const Film& film, float exposure = 1.0f, const std::vector<float>* beauty = nullptr,
                                      Tonemapper tonemapper = Tonemapper::Aces);

} // namespace lucent
