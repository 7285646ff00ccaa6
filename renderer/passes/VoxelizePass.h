#pragma once
// VXGI's voxel grid (after IDKEngine): the scene rasterized into an empty framebuffer (no
// attachments) once per axis, each fragment's outgoing radiance (direct light with the shadow
// map, emission) kept by imageAtomicMax in three r32ui images, merged into an rgba16f 3D
// texture of premultiplied radiance and opacity, then mips: six directional chains (each level
// composites its blocks front to back along one direction, so thin walls stay opaque) or one
// chain of plain averages (which leaks light through thin walls).
// Conservative rasterization where the GPU has it (NV_conservative_raster); plain otherwise.

#include "GlCapabilities.h"
#include "GpuScene.h"
#include "VoxelGridLayout.h"
#include "gl/GlHandle.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <cstdint>
#include <filesystem>

namespace lucent {

class ShadowCubePass;

class ShadowPass;

class VoxelizePass
{
public:
    VoxelizePass(const std::filesystem::path& shaderRoot, const GlCapabilities& caps);

    /// Voxelizes `gpu`'s scene into `layout` (textures reallocated when its size changes). The
    /// shadow pass, when given, must have rendered `shadowLight` already. Returns draw calls.
    int voxelize(const GpuScene& gpu, const VoxelGridLayout& layout, const ShadowPass* shadow, int shadowLight);

    const VoxelGridLayout& layout() const { return m_layout; }
    /// rgba16f, premultiplied radiance and opacity; its full mip chain when the layout is not
    /// anisotropic, level 0 only when it is. Empty before voxelize().
    const gl::Texture& grid() const { return m_grid; }
    /// The directional mips: level k holds grid level k + 1 as seen travelling +x, -x, +y, -y,
    /// +z, -z. Empty unless the layout is anisotropic.
    const gl::Texture& anisotropic(int direction) const { return m_anisotropic[direction]; }
    /// Counts voxelizations that filled the grid: a reader of the grid re-reads when it moves.
    std::uint64_t generation() const { return m_generation; }
    /// Bytes of the grid's textures as allocated (0 before the first voxelization).
    std::size_t gpuBytes() const;
    /// Gives the textures back (VXGI turned off); the next voxelize() allocates them again.
    void release();

    /// What cones of the bounce passes see when they leave the grid (the renderer's sky).
    void setSky(const glm::vec3& radiance) { m_sky = radiance; }

    /// Point and spot light shadows to look up (null: none); ShadowCubePass renders them first.
    void setPointShadows(const ShadowCubePass* cubes) { m_pointShadows = cubes; }

private:
    int drawScene(const GpuScene& gpu, const ShadowPass* shadow, int shadowLight, bool indirect);
    void merge();
    void buildMips();

    gl::Program m_voxelize, m_merge, m_mip, m_mipAnisotropic;
    gl::Texture m_channels[3]; ///< r32ui: the float bits of red, green and blue
    gl::Texture m_grid;
    gl::Texture m_anisotropic[6];
    gl::GlHandle<gl::deleteFramebuffer> m_empty; ///< a framebuffer without attachments
    VoxelGridLayout m_layout;
    bool m_conservative = false;
    glm::vec3 m_sky{0.0f};
    std::uint64_t m_generation = 0;
    const ShadowCubePass* m_pointShadows = nullptr;
};

} // namespace lucent
