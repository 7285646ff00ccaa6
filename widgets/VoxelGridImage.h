#pragma once
// Pictures of VXGI's voxel grid for the voxel-grid dock, made on the CPU from one mip level read
// back from the GPU: a ray-marched view from a camera and an axis-aligned slice, of the radiance
// (premultiplied, tonemapped) or the opacity. No GL here, so it is tested on its own.

#include "scene/RenderScene.h"

#include <QImage>

#include <glm/glm.hpp>

#include <vector>

namespace lucent {

/// One level of the grid: RGBA (premultiplied radiance, opacity), x fastest, over [min, max].
struct VoxelLevel
{
    glm::ivec3 size{0};
    glm::vec3 min{0.0f}, max{0.0f};
    std::vector<float> rgba;

    bool empty() const { return size.x <= 0 || rgba.size() != std::size_t(size.x) * size.y * size.z * 4; }
    glm::vec4 at(glm::ivec3 v) const
    {
        const std::size_t i = ((std::size_t(v.z) * size.y + v.y) * size.x + v.x) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
    /// Share of voxels with any opacity.
    double occupancy() const;
};

enum class VoxelChannel { Radiance, Opacity };

class VoxelGridImage
{
public:
    /// The slice `index` across `axis` (0 x, 1 y, 2 z), one pixel per voxel, +y (or +z) up.
    static QImage slice(const VoxelLevel& level, int axis, int index, VoxelChannel channel, float exposure = 1.0f);
    /// What `camera` sees of the grid, compositing voxels front to back (nearest voxel, half-voxel
    /// steps); empty space shows a dark checkerboard.
    static QImage rayMarch(const VoxelLevel& level, const RenderCamera& camera, int width, int height,
                           VoxelChannel channel, float exposure = 1.0f);
};

} // namespace lucent
