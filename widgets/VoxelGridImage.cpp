#include "VoxelGridImage.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

/// A display colour: radiance tonemapped (Reinhard on exposure-scaled values), opacity as grey
/// as it is; both sRGB-encoded.
QRgb display(glm::vec3 v, VoxelChannel channel, float exposure)
{
    if (channel == VoxelChannel::Radiance) {
        v *= exposure;
        v = v / (1.0f + v);
    }
    auto srgb = [](float x) {
        x = std::clamp(x, 0.0f, 1.0f);
        x = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
        return int(std::lround(x * 255.0f));
    };
    return qRgb(srgb(v.r), srgb(v.g), srgb(v.b));
}

/// What a sample contributes in `channel`: its premultiplied radiance, or its opacity as grey.
glm::vec4 sampleOf(glm::vec4 c, VoxelChannel channel) { return channel == VoxelChannel::Opacity ? glm::vec4(c.a) : c; }

glm::vec4 background(int x, int y) { return glm::vec4(((x / 8 + y / 8) & 1) ? 0.06f : 0.1f); }

} // namespace

double VoxelLevel::occupancy() const
{
    if (empty())
        return 0.0;
    std::size_t n = 0;
    for (std::size_t i = 3; i < rgba.size(); i += 4)
        n += rgba[i] > 0.0f;
    return double(n) / double(rgba.size() / 4);
}

QImage VoxelGridImage::slice(const VoxelLevel& level, int axis, int index, VoxelChannel channel, float exposure)
{
    if (level.empty() || axis < 0 || axis > 2)
        return {};
    // Across x the picture is (z, y), across y (x, z), across z (x, y): the other two axes in order.
    const int u = axis == 0 ? 2 : 0, v = axis == 1 ? 2 : 1;
    index = std::clamp(index, 0, level.size[axis] - 1);
    QImage image(level.size[u], level.size[v], QImage::Format_RGB32);
    for (int j = 0; j < level.size[v]; ++j)
        for (int i = 0; i < level.size[u]; ++i) {
            glm::ivec3 p;
            p[axis] = index;
            p[u] = i;
            p[v] = j;
            const glm::vec4 c = sampleOf(level.at(p), channel);
            const glm::vec3 bg(background(i * 8, j * 8));
            image.setPixel(i, level.size[v] - 1 - j, display(glm::vec3(c) + (1.0f - c.a) * bg, channel, exposure));
        }
    return image;
}

QImage VoxelGridImage::rayMarch(const VoxelLevel& level, const RenderCamera& camera, int width, int height,
                                VoxelChannel channel, float exposure)
{
    if (level.empty() || width <= 0 || height <= 0)
        return {};
    QImage image(width, height, QImage::Format_RGB32);
    const glm::mat4 toWorld = glm::inverse(camera.view);
    const glm::vec3 extent = level.max - level.min;
    const glm::vec3 voxel = extent / glm::vec3(level.size);
    const float step = 0.5f * std::min({voxel.x, voxel.y, voxel.z});
    const float aspect = float(width) / float(height);
    const float th = std::tan(0.5f * camera.yfov);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float ndcX = 2.0f * (x + 0.5f) / width - 1.0f, ndcY = 1.0f - 2.0f * (y + 0.5f) / height;
            glm::vec3 o(0.0f), d;
            if (camera.orthographic) {
                o = glm::vec3(ndcX * camera.ymag * aspect, ndcY * camera.ymag, 0.0f);
                d = glm::vec3(0.0f, 0.0f, -1.0f);
            } else {
                d = glm::normalize(glm::vec3(ndcX * th * aspect, ndcY * th, -1.0f));
            }
            o = glm::vec3(toWorld * glm::vec4(o, 1.0f));
            d = glm::normalize(glm::mat3(toWorld) * d);
            // Slab test against the grid box.
            const glm::vec3 inv = 1.0f / d;
            const glm::vec3 t0 = (level.min - o) * inv, t1 = (level.max - o) * inv;
            const glm::vec3 lo = glm::min(t0, t1), hi = glm::max(t0, t1);
            float tNear = std::max({lo.x, lo.y, lo.z, 0.0f}), tFar = std::min({hi.x, hi.y, hi.z});
            glm::vec4 sum(0.0f);
            for (float t = tNear + 0.5f * step; t < tFar && sum.a < 0.995f; t += step) {
                const glm::vec3 g = (o + d * t - level.min) / voxel;
                const glm::ivec3 v = glm::clamp(glm::ivec3(glm::floor(g)), glm::ivec3(0), level.size - 1);
                glm::vec4 s = sampleOf(level.at(v), channel);
                // Half-voxel steps: each sample's opacity over half its voxel.
                if (s.a > 0.0f) {
                    const float a = 1.0f - std::sqrt(1.0f - std::min(s.a, 0.9999f));
                    s *= a / s.a;
                }
                sum += (1.0f - sum.a) * s;
            }
            const glm::vec3 bg(background(x, y));
            image.setPixel(x, y, display(glm::vec3(sum) + (1.0f - sum.a) * bg, channel, exposure));
        }
    return image;
}

} // namespace lucent
