#pragma once
// Where VXGI's voxel grid lies and how many voxels it has: cubic voxels, `resolution` of them
// along the box's longest side and proportionally fewer along the others (a flat scene gets a
// flat grid: memory follows the scene, not resolution^3). Pure arithmetic, tested on the CPU.

#include "RenderSettings.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>

namespace lucent {

/// One kind of 3D texture the grid needs: `count` of them, each `size` with `levels` mip
/// levels (0: a full chain) of `format` (a GL sized internal format).
struct VoxelTextureSpec
{
    unsigned format = 0;
    glm::ivec3 size{0};
    int levels = 1;
    int count = 0;
};

struct VoxelGridLayout
{
    glm::vec3 min{0.0f}, max{0.0f}; ///< world space: the box the voxels fill exactly
    glm::ivec3 size{0};             ///< voxels per axis, each a multiple of 8 (three even mip levels)
    float voxelSize = 0.0f;         ///< world units per voxel along every axis

    bool empty() const { return size.x <= 0; }
    std::size_t voxelCount() const { return std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z); }
    bool anisotropic = true; ///< six directional mip chains (VoxelGridSettings::anisotropic)
    int bounces = 1;         ///< VoxelGridSettings::bounces, clamped to 0..kMaxBounces

    /// What VoxelizePass allocates for this layout: voxelization's three r32ui channels, the
    /// rgba16f radiance grid (level 0 alone, or its full chain when not anisotropic) and the six
    /// half-size directional rgba16f chains (count 0 when not anisotropic). Empty layout: none.
    std::array<VoxelTextureSpec, 3> textures() const;
    /// Bytes of textures()' storage (gl::Texture::storageBytes, the arithmetic the allocated
    /// textures report): what the grid costs before it is allocated.
    std::size_t gpuBytes() const;

    /// The layout for `settings` over a scene whose world box is [sceneMin, sceneMax] (min > max:
    /// empty scene). The box used (the scene's with a voxel's margin, or the settings' own) is
    /// centred in the grid; a degenerate or non-finite box gives an empty layout.
    static VoxelGridLayout compute(const VoxelGridSettings& settings, glm::vec3 sceneMin, glm::vec3 sceneMax);
    /// As compute(), and with settings.followCamera the box of the explicit bounds' size centred
    /// on `camera`, snapped to whole voxels.
    static VoxelGridLayout compute(const VoxelGridSettings& settings, glm::vec3 sceneMin, glm::vec3 sceneMax, glm::vec3 camera);
    bool operator==(const VoxelGridLayout&) const = default;
};

} // namespace lucent
