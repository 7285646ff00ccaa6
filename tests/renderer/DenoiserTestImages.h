#pragma once
// Synthetic denoiser inputs with a known clean image: AOVs, the clean colour, and noise models
// at fixed seeds (std::mt19937 is specified bit for bit; the noise is shaped here, not by the
// standard library's distributions, whose output differs between implementations).
#include "denoise/DenoiseImage.h"

#include <cstdint>

namespace lucent::test {

struct DenoiseScene
{
    DenoiseImage clean, albedo, normal;
    int edgeX = -1; ///< first column of the right-hand region, or -1
};

/// Two surfaces side by side, split at column width/2: different albedo, normals 45 degrees apart,
/// each shaded by a smooth falloff from one light (so the irradiance jumps at the split too). The
/// top `skyRows` rows hit nothing: albedo 0, normal 0, a noise-free sky colour.
DenoiseScene twoSurfaces(int width, int height, int skyRows = 16);
/// One plane with a checkerboard albedo of `cell`-pixel squares under smooth light: the texture
/// lives in the albedo only.
DenoiseScene checkerPlane(int width, int height, int cell);

/// Independent Gaussian noise per channel with a standard deviation of `relative` times the clean
/// value, on surface pixels only (sky stays clean, as a directly seen environment does).
DenoiseImage gaussianNoise(const DenoiseScene& scene, float relative, std::uint32_t seed);
/// Monte-Carlo-like noise: the mean of `spp` samples, each the clean value times a Pareto
/// (alpha 3, mean 1) variable shared by the three channels: heavy tails, rare bright fireflies.
DenoiseImage monteCarloNoise(const DenoiseScene& scene, int spp, std::uint32_t seed);

/// RMSE over the pixels of columns [x0, x1) (rows with a surface only).
double rmseInColumns(const DenoiseImage& a, const DenoiseImage& b, const DenoiseImage& normal, int x0, int x1);
/// Root mean square of an image's surface pixels (the scale the errors are compared with).
double rmsOfSurface(const DenoiseImage& image, const DenoiseImage& normal);

} // namespace lucent::test
