#include "DenoiseImage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lucent {

DenoiseImage::DenoiseImage(int w, int h, const glm::vec3& fill)
    : width(std::max(w, 0)), height(std::max(h, 0))
{
    rgb.resize(pixelCount() * 3);
    for (std::size_t i = 0; i < pixelCount(); ++i) {
        rgb[i * 3 + 0] = fill.x;
        rgb[i * 3 + 1] = fill.y;
        rgb[i * 3 + 2] = fill.z;
    }
}

double rmse(const DenoiseImage& a, const DenoiseImage& b)
{
    if (!a.sameSize(b) || !a.consistent() || !b.consistent())
        throw std::invalid_argument("rmse: images differ in size");
    if (a.rgb.empty())
        return 0.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = double(a.rgb[i]) - double(b.rgb[i]);
        sum += d * d;
    }
    return std::sqrt(sum / double(a.rgb.size()));
}

namespace {
template<typename F>
DenoiseImage mapped(const DenoiseImage& in, F f)
{
    DenoiseImage out = in;
    for (float& v : out.rgb)
        v = f(v);
    return out;
}
} // namespace

DenoiseImage sanitizedColour(const DenoiseImage& colour)
{
    return mapped(colour, [](float v) { return std::isfinite(v) && v > 0.0f ? v : 0.0f; });
}

DenoiseImage sanitizedAlbedo(const DenoiseImage& albedo)
{
    return mapped(albedo, [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f); });
}

DenoiseImage sanitizedNormal(const DenoiseImage& normal)
{
    // A normal with one NaN component has no direction at all: the whole pixel becomes "no hit".
    DenoiseImage out = normal;
    for (std::size_t i = 0; i + 2 < out.rgb.size(); i += 3) {
        float* n = &out.rgb[i];
        const bool bad = std::isnan(n[0]) || std::isnan(n[1]) || std::isnan(n[2]);
        for (int c = 0; c < 3; ++c)
            n[c] = bad ? 0.0f : std::clamp(n[c], -1.0f, 1.0f);
    }
    return out;
}

} // namespace lucent
