#pragma once
// Where VXGI's voxel grid lies and how many voxels it has: cubic voxels, `resolution` of them
// along the box's longest side and proportionally fewer along the others (a flat scene gets a
// flat grid: memory follows the scene, not resolution^3). Pure arithmetic, tested on the CPU.

#include "RenderSettings.h"

#include <glm/glm.hpp>

#include <cstddef>

namespace lucent {

struct VoxelGridLayout
{
    glm::vec3 min{0.0f}, max{0.0f}; ///< world space: the box the voxels fill exactly
    glm::ivec3 size{0};             ///< voxels per axis, each a multiple of 8 (three even mip levels)
    float voxelSize = 0.0f;         ///< world units per voxel along every axis

    bool empty() const { return size.x <= 0; }
    std::size_t voxelCount() const { return std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z); }
    bool anisotropic = true; ///< six directional mip chains (VoxelGridSettings::anisotropic)
    int bounces = 1;         ///< VoxelGridSettings::bounces, clamped to 0..kMaxBounces

    /// The radiance grid (rgba16f: level 0, then six half-size directional mip chains or one
    /// isotropic chain) and voxelization's three r32ui images.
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
