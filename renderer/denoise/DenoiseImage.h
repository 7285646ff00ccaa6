#pragma once
// The denoisers' image: linear float RGB, interleaved, top-down rows. Used for the noisy colour
// (HDR radiance), the albedo AOV (in [0,1]) and the normal AOV (world space, in [-1,1]); a pixel
// whose camera ray hit nothing has albedo 0 and normal 0.
#include <glm/vec3.hpp>

#include <cstddef>
#include <utility>
#include <vector>

namespace lucent {

struct DenoiseImage
{
    int width = 0;
    int height = 0;
    std::vector<float> rgb; ///< width * height * 3 floats

    DenoiseImage() = default;
    DenoiseImage(int w, int h, const glm::vec3& fill = glm::vec3(0.0f));
    /// Takes `pixels` as they are (a Film's radianceImage() and the like); consistent() says
    /// whether their count fits the size.
    DenoiseImage(int w, int h, std::vector<float> pixels) : width(w), height(h), rgb(std::move(pixels)) {}

    bool empty() const { return width <= 0 || height <= 0; }
    std::size_t pixelCount() const { return std::size_t(width) * std::size_t(height); }
    bool sameSize(const DenoiseImage& o) const { return width == o.width && height == o.height; }
    /// Whether the buffer holds exactly width * height pixels (guards against hand-built images).
    bool consistent() const { return width >= 0 && height >= 0 && rgb.size() == pixelCount() * 3; }

    glm::vec3 at(int x, int y) const
    {
        const float* p = &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
        return {p[0], p[1], p[2]};
    }
    void set(int x, int y, const glm::vec3& v)
    {
        float* p = &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
        p[0] = v.x;
        p[1] = v.y;
        p[2] = v.z;
    }
};

/// Root mean square difference over all channels of two images of the same size (the error the
/// path tracer reports before and after denoising); throws std::invalid_argument on a size mismatch.
double rmse(const DenoiseImage& a, const DenoiseImage& b);

/// Colour made safe to filter: NaN and infinite channels become 0, negative ones 0.
DenoiseImage sanitizedColour(const DenoiseImage& colour);
/// Albedo clamped to [0,1], NaN to 0.
DenoiseImage sanitizedAlbedo(const DenoiseImage& albedo);
/// Normals clamped to [-1,1]; a pixel with a NaN component becomes 0 (reads as "no hit").
DenoiseImage sanitizedNormal(const DenoiseImage& normal);

} // namespace lucent
