#include "VoxelGridLayout.h"

#include "gl/Texture.h"

#include <algorithm>
#include <cmath>

namespace lucent {

std::array<VoxelTextureSpec, 3> VoxelGridLayout::textures() const
{
    if (empty())
        return {};
    return {VoxelTextureSpec{GL_R32UI, size, 1, 3}, VoxelTextureSpec{GL_RGBA16F, size, anisotropic ? 1 : 0, 1},
            VoxelTextureSpec{GL_RGBA16F, size / 2, 0, anisotropic ? 6 : 0}};
}

std::size_t VoxelGridLayout::gpuBytes() const
{
    std::size_t n = 0;
    for (const VoxelTextureSpec& t : textures())
        if (t.count > 0)
            n += std::size_t(t.count) *
                 gl::Texture::storageBytes(GL_TEXTURE_3D, t.format, t.size.x, t.size.y, t.size.z, t.levels);
    return n;
}

VoxelGridLayout VoxelGridLayout::compute(const VoxelGridSettings& settings, glm::vec3 lo, glm::vec3 hi)
{
    VoxelGridLayout g;
    g.anisotropic = settings.anisotropic;
    g.bounces = std::clamp(settings.bounces, 0, VoxelGridSettings::kMaxBounces);
    if (!settings.automaticBounds) {
        lo = glm::min(settings.min, settings.max);
        hi = glm::max(settings.min, settings.max);
    }
    const glm::vec3 extent = hi - lo;
    const float longest = std::max({extent.x, extent.y, extent.z});
    if (!std::isfinite(longest) || !std::isfinite(lo.x + lo.y + lo.z) || !(longest > 0.0f))
        return g;
    const int resolution = std::clamp(settings.resolution, VoxelGridSettings::kMinResolution, VoxelGridSettings::kMaxResolution);
    // Automatic bounds get a voxel of margin on every side, so surfaces on the scene's box (a
    // floor, the Cornell box's walls) fall inside the grid rather than on its edge.
    const int inner = settings.automaticBounds ? resolution - 2 : resolution;
    g.voxelSize = longest / float(inner);
    const glm::vec3 centre = 0.5f * (lo + hi);
    for (int a = 0; a < 3; ++a) {
        const int needed = int(std::ceil(extent[a] / g.voxelSize - 1e-4f)) + (settings.automaticBounds ? 2 : 0);
        g.size[a] = std::clamp((needed + 7) / 8 * 8, 8, (resolution + 7) / 8 * 8);
    }
    const glm::vec3 half = 0.5f * glm::vec3(g.size) * g.voxelSize;
    g.min = centre - half;
    g.max = centre + half;
    return g;
}

VoxelGridLayout VoxelGridLayout::compute(const VoxelGridSettings& settings, glm::vec3 sceneMin, glm::vec3 sceneMax,
                                         glm::vec3 camera)
{
    if (!settings.followCamera || !std::isfinite(camera.x + camera.y + camera.z))
        return compute(settings, sceneMin, sceneMax);
    // The explicit box's size around the camera; its layout gives the voxel size to snap to.
    VoxelGridSettings s = settings;
    s.automaticBounds = false;
    const glm::vec3 half = 0.5f * glm::abs(settings.max - settings.min);
    s.min = -half;
    s.max = half;
    VoxelGridLayout g = compute(s, sceneMin, sceneMax);
    if (g.empty())
        return g;
    const glm::vec3 centre = glm::round(camera / g.voxelSize) * g.voxelSize;
    g.min += centre;
    g.max += centre;
    return g;
}

} // namespace lucent
