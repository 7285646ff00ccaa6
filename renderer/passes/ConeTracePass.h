#pragma once
// VXGI's indirect light: a compute pass at render resolution over GbufferPass's opaque
// G-buffer, tracing diffuse cones and a specular cone through VoxelizePass's grid and adding the
// result to the HDR image (in place of the sky ambient term).

#include "GbufferPass.h"
#include "VoxelizePass.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <filesystem>

namespace lucent {

class ConeTracePass
{
public:
    explicit ConeTracePass(const std::filesystem::path& shaderRoot);

    /// Adds indirect light to `gbuffer`'s colour target.
    /// `sky`: the radiance a cone sees when it leaves the grid unblocked. `scale`: render pixels
    /// per traced pixel along each axis (1: every pixel traces; 2: a quarter of them do and the
    /// rest is upsampled across alike surfaces).
    void render(const GbufferPass& gbuffer, const VoxelizePass& voxels, const glm::mat4& viewProj,
                const glm::vec3& cameraPos, const glm::vec3& sky, int scale = 2);

    /// The indirect term of the last frame alone (RGBA16F at render resolution).
    const gl::Texture& indirect() const { return m_indirect; }

private:
    gl::Program m_trace, m_composite;
    gl::Texture m_indirect;
    gl::Texture m_diffuseLight, m_specularLight; ///< traced resolution: the cones' light
};

} // namespace lucent
