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

} // namespace

QImage pathTraceDisplayImage(const std::vector<float>& data, int width, int height, PathTraceLayer layer, float exposure)
{
    const int channels = layer == PathTraceLayer::Depth ? 1 : 3;
    if (width <= 0 || height <= 0 || data.size() < std::size_t(width) * std::size_t(height) * std::size_t(channels))
        return {};
    QImage image(width, height, QImage::Format_RGB32);
    float farthest = 0.0f;
    if (layer == PathTraceLayer::Depth)
        for (float d : data)
            if (std::isfinite(d))
                farthest = std::max(farthest, d);
    for (int y = 0; y < height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < width; ++x) {
            const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels);
            float c[3];
            switch (layer) {
            case PathTraceLayer::Radiance:
                for (int k = 0; k < 3; ++k)
                    c[k] = displayValue(data[i + std::size_t(k)], exposure);
                break;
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
            }
            row[x] = qRgb(byte(c[0]), byte(c[1]), byte(c[2]));
        }
    }
    return image;
}

} // namespace lucent
