#include "VoxelGridLayout.h"

#include <algorithm>
#include <cmath>

namespace lucent {

std::size_t VoxelGridLayout::gpuBytes() const
{
    // rgba16f: 8 bytes a voxel; a mip chain below it adds 1/7 of that, six directional chains
    // of half the size 6/7; three r32ui: 12 bytes.
    const std::size_t n = voxelCount();
    return n * 8 + (anisotropic ? n * 8 * 6 / 7 : n * 8 / 7) + n * 12;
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
