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

    /// Temporal accumulation: each frame turns the diffuse cones and moves their first sample
    /// (a different jitter per frame), and blends the result into the history reprojected by
    /// the G-buffer's velocity, over up to `frames` frames (1: off, every frame stands alone).
    /// The history is dropped when the grid is voxelized again or the size changes.
    void setTemporalFrames(int frames) { m_temporalFrames = frames; }
    /// The next frame starts a new history (the last one traced is not the last frame drawn).
    void resetHistory() { m_historyValid = false; }
    /// Starts the jitter sequence over as well: the next frames turn the cones as the first
    /// frames did, so an image does not depend on how many were drawn before it (video frames
    /// rendered in any order or on any machine come out the same).
    void restartSequence()
    {
        m_historyValid = false;
        m_frame = 0;
    }
    /// Frames the history of the centre pixel holds (1 after a reset), for tests and the
    /// viewport's decision to keep refining; reads back one texel.
    int accumulatedFrames() const;

    /// The specular cone light of the last frame, at the traced resolution, before the pixel's
    /// own f0 and occlusion (what SSR replaces where its ray finds a surface on screen).
    const gl::Texture& specularLight() const { return m_historyValid ? m_historySpecular[m_current] : m_specularLight; }
    /// The indirect term of the last frame alone (RGBA16F at render resolution).
    const gl::Texture& indirect() const { return m_indirect; }
    /// Bytes of its targets as allocated.
    std::size_t gpuBytes() const;
    /// Gives the targets back (VXGI turned off); the next render() allocates them again.
    void release();

private:
    gl::Program m_trace, m_temporal, m_composite;
    gl::Texture m_indirect;
    gl::Texture m_diffuseLight, m_specularLight; ///< traced resolution: this frame's cone light
    /// Traced resolution, ping-ponged: the accumulated diffuse (a: distance) and specular (a:
    /// frames) light; m_current is the one this frame wrote.
    gl::Texture m_historyDiffuse[2], m_historySpecular[2];
    int m_current = 0;
    bool m_historyValid = false;
    std::uint64_t m_voxelGeneration = 0;
    int m_temporalFrames = 8;
    unsigned m_frame = 0;
    glm::vec3 m_prevCameraPos{0.0f};
};

} // namespace lucent
