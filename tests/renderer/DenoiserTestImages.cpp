#include "DenoiserTestImages.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace lucent::test {

namespace {

const glm::vec3 kSky(0.5f, 0.7f, 1.0f);

bool isSurface(const DenoiseImage& normal, int x, int y)
{
    const glm::vec3 n = normal.at(x, y);
    return glm::dot(n, n) > 0.0f;
}

/// A uniform double in (0, 1) from 53 random bits, never 0 (the Pareto sample divides by it).
double uniformOpen(std::mt19937& rng)
{
    const std::uint64_t hi = rng() >> 5, lo = rng() >> 6; // 27 + 26 bits
    return (double(hi * 67108864u + lo) + 0.5) / 9007199254740992.0;
}

/// Box-Muller: one standard normal sample.
double standardNormal(std::mt19937& rng)
{
    const double u1 = uniformOpen(rng), u2 = uniformOpen(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// The light's falloff over the image: smooth, from about 1 near the light to 0.2 at the corners.
float falloff(int x, int y, int width, int height)
{
    const float dx = (float(x) - 0.3f * float(width)) / float(width);
    const float dy = (float(y) - 0.6f * float(height)) / float(height);
    return 1.0f / (1.0f + 4.0f * (dx * dx + dy * dy));
}

} // namespace

DenoiseScene twoSurfaces(int width, int height, int skyRows)
{
    DenoiseScene s;
    s.clean = DenoiseImage(width, height);
    s.albedo = DenoiseImage(width, height);
    s.normal = DenoiseImage(width, height);
    s.edgeX = width / 2;
    const glm::vec3 light = glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f));
    const glm::vec3 leftAlbedo(0.75f, 0.35f, 0.2f), rightAlbedo(0.2f, 0.45f, 0.8f);
    const glm::vec3 leftNormal(0.0f, 0.0f, 1.0f), rightNormal = glm::normalize(glm::vec3(1.0f, 0.0f, 1.0f));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (y < skyRows) {
                s.clean.set(x, y, kSky);
                continue;
            }
            const bool left = x < s.edgeX;
            const glm::vec3 a = left ? leftAlbedo : rightAlbedo, n = left ? leftNormal : rightNormal;
            const float irradiance = 3.0f * std::max(0.0f, glm::dot(n, light)) * falloff(x, y, width, height);
            s.albedo.set(x, y, a);
            s.normal.set(x, y, n);
            s.clean.set(x, y, a * irradiance);
        }
    return s;
}

DenoiseScene checkerPlane(int width, int height, int cell)
{
    DenoiseScene s;
    s.clean = DenoiseImage(width, height);
    s.albedo = DenoiseImage(width, height);
    s.normal = DenoiseImage(width, height, glm::vec3(0.0f, 1.0f, 0.0f));
    const glm::vec3 dark(0.1f, 0.1f, 0.12f), bright(0.85f, 0.8f, 0.7f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 a = ((x / cell + y / cell) % 2 == 0) ? bright : dark;
            s.albedo.set(x, y, a);
            s.clean.set(x, y, a * 2.0f * falloff(x, y, width, height));
        }
    return s;
}

DenoiseImage gaussianNoise(const DenoiseScene& scene, float relative, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    DenoiseImage out = scene.clean;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            if (!isSurface(scene.normal, x, y))
                continue;
            glm::vec3 c = out.at(x, y);
            for (int k = 0; k < 3; ++k)
                c[k] = float(std::max(0.0, double(c[k]) * (1.0 + double(relative) * standardNormal(rng))));
            out.set(x, y, c);
        }
    return out;
}

DenoiseImage monteCarloNoise(const DenoiseScene& scene, int spp, std::uint32_t seed)
{
    // Pareto with alpha 3 and minimum 2/3 has mean 1 and variance 1/3: finite, but with a tail.
    constexpr double alpha = 3.0, minimum = 2.0 / 3.0;
    std::mt19937 rng(seed);
    DenoiseImage out = scene.clean;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            if (!isSurface(scene.normal, x, y))
                continue;
            double sum = 0.0;
            for (int i = 0; i < spp; ++i)
                sum += minimum * std::pow(uniformOpen(rng), -1.0 / alpha);
            out.set(x, y, out.at(x, y) * float(sum / spp));
        }
    return out;
}

double rmseInColumns(const DenoiseImage& a, const DenoiseImage& b, const DenoiseImage& normal, int x0, int x1)
{
    double sum = 0.0;
    std::size_t count = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, a.width); ++x) {
            if (!isSurface(normal, x, y))
                continue;
            const glm::vec3 d = a.at(x, y) - b.at(x, y);
            sum += double(glm::dot(d, d));
            count += 3;
        }
    return count ? std::sqrt(sum / double(count)) : 0.0;
}

double rmsOfSurface(const DenoiseImage& image, const DenoiseImage& normal)
{
    return rmseInColumns(image, DenoiseImage(image.width, image.height), normal, 0, image.width);
}

} // namespace lucent::test
