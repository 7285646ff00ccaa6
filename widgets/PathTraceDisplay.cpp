#include "PathTraceDisplay.h"

#include "pathtrace/DisplayTransform.h"

#include <algorithm>
#include <cmath>

namespace lucent {
namespace {

int byte(float v)
{
    if (!(v >= 0.0f)) // NaN too: shown black, as the rasterizer does
        return 0;
    return int(std::lround(std::min(v, 1.0f) * 255.0f));
}

/// The heat ramp's stops (sRGB), evenly spaced: luminance rises from each to the next.
constexpr float kHeatStops[][3] = {
    {0.03f, 0.03f, 0.10f}, {0.18f, 0.10f, 0.55f}, {0.62f, 0.12f, 0.62f},
    {0.93f, 0.30f, 0.22f}, {1.00f, 0.68f, 0.05f}, {1.00f, 1.00f, 0.78f},
};
constexpr int kHeatStopCount = int(sizeof kHeatStops / sizeof kHeatStops[0]);

} // namespace

float pathTraceHeatScale(const std::vector<float>& heat)
{
    std::vector<float> nodes;
    nodes.reserve(heat.size() / 2);
    for (std::size_t i = 0; i + 1 < heat.size(); i += 2)
        if (std::isfinite(heat[i]))
            nodes.push_back(heat[i]);
    if (nodes.empty())
        return 1.0f;
    const auto at = nodes.begin() + std::ptrdiff_t((nodes.size() - 1) * 99 / 100);
    std::nth_element(nodes.begin(), at, nodes.end());
    return std::max(*at, 1.0f);
}

QRgb pathTraceHeatColour(float t)
{
    const float x = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * float(kHeatStopCount - 1);
    const int k = std::min(int(x), kHeatStopCount - 2);
    const float f = x - float(k);
    float c[3];
    for (int i = 0; i < 3; ++i)
        c[i] = kHeatStops[k][i] + (kHeatStops[k + 1][i] - kHeatStops[k][i]) * f;
    return qRgb(byte(c[0]), byte(c[1]), byte(c[2]));
}

QImage pathTraceDisplayImage(const std::vector<float>& data, int width, int height, PathTraceLayer layer, float exposure,
                             Tonemapper tonemapper)
{
    const int channels = layer == PathTraceLayer::Depth ? 1 : layer == PathTraceLayer::Heat ? 2 : 3;
    if (width <= 0 || height <= 0 || data.size() < std::size_t(width) * std::size_t(height) * std::size_t(channels))
        return {};
    QImage image(width, height, QImage::Format_RGB32);
    float farthest = 0.0f;
    if (layer == PathTraceLayer::Depth)
        for (float d : data)
            if (std::isfinite(d))
                farthest = std::max(farthest, d);
    const float heatScale = layer == PathTraceLayer::Heat ? pathTraceHeatScale(data) : 1.0f;
    for (int y = 0; y < height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < width; ++x) {
            const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels);
            if (layer == PathTraceLayer::Heat) {
                row[x] = pathTraceHeatColour(data[i] / heatScale);
                continue;
            }
            float c[3] = {0.0f, 0.0f, 0.0f};
            switch (layer) {
            case PathTraceLayer::Radiance: {
                const glm::vec3 d = displayColor({data[i], data[i + 1], data[i + 2]}, exposure, tonemapper);
                c[0] = d.r;
                c[1] = d.g;
                c[2] = d.b;
                break;
            }
            case PathTraceLayer::Albedo:
                for (int k = 0; k < 3; ++k)
                    c[k] = linearToSrgb(std::clamp(data[i + std::size_t(k)], 0.0f, 1.0f));
                break;
            case PathTraceLayer::Normal:
                for (int k = 0; k < 3; ++k) {
                    const float n = data[i + std::size_t(k)];
                    c[k] = n == 0.0f && data[i] == 0.0f && data[i + 1] == 0.0f && data[i + 2] == 0.0f ? 0.0f : 0.5f + 0.5f * n;
                }
                break;
            case PathTraceLayer::Depth: {
                const float d = data[i];
                const float g = d > 0.0f && farthest > 0.0f ? 1.0f - 0.85f * d / farthest : 0.0f;
                c[0] = c[1] = c[2] = g;
                break;
            }
            case PathTraceLayer::Heat:
                break; // coloured above
            }
            row[x] = qRgb(byte(c[0]), byte(c[1]), byte(c[2]));
        }
    }
    return image;
}

} // namespace lucent
