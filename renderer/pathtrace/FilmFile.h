#pragma once
// Writes a Film: EXR holds the linear radiance (exposure 1, no tonemapping) as R, G, B with the
// denoiser's auxiliary images as extra channels (albedo.R/G/B, normal.X/Y/Z, depth.Z) and, for
// a film with traversal heat, heat.nodes and heat.triangles (means per camera sample); other
// formats get the rasterizer's display transform (ACES fit, then sRGB).

#include "Film.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lucent {

/// Throws std::runtime_error when the file cannot be written.
void writeFilmExr(const std::string& path, const Film& film, bool withAovs = true);
void writeFilmDisplay(const std::string& path, const Film& film, float exposure = 1.0f);
/// The display transform of shaders/tonemap.frag: RGBA8, rows top-down.
std::vector<std::uint8_t> tonemapFilm(const Film& film, float exposure = 1.0f);

} // namespace lucent
