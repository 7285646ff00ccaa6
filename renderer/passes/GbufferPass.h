#pragma once
// The deferred renderer's geometry pass: every opaque and alpha-masked surface into a G-buffer
// once, so lighting, VXGI's cones and the ray-traced shadows run per pixel and not per
// overdrawn fragment. The framebuffer also holds the HDR colour target the later passes write
// and the blended surfaces are drawn into.

#include "DrawList.h"
#include "GpuScene.h"
#include "gl/Buffer.h"
#include "gl/BufferTexture.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"

#include <filesystem>
#include <vector>

namespace lucent {

class GbufferPass
{
public:
    /// Attachments of target(), with what each holds (shaders/gbuffer.frag).
    enum Attachment
    {
        Color = 0,           ///< RGBA16F linear HDR: the sky colour, then the lit image
        NormalRoughness = 1, ///< RGBA16F shading normal, roughness
        DiffuseAo = 2,       ///< RGBA16F (1 - metallic) * albedo, occlusion
        Specular = 3,        ///< RGBA16F f0, f90
        Emissive = 4,        ///< RGBA16F emission (unlit surfaces: their colour), a: 1 lit, 0 unlit
        VelocityNormal = 5,  ///< RGBA16F screen motion since the last frame (uv), geometric normal
        AttachmentCount = 6
    };

    explicit GbufferPass(const std::filesystem::path& shaderRoot);
    void resize(int width, int height);
    /// The pass in three steps, for occlusion culling's two phases: begin() clears colour to
    /// `sky` and the rest to zero; draw() adds the opaque and masked surfaces (any number of
    /// times: each phase's); finish() keeps the instances' matrices for the next frame's
    /// velocity. prevViewProj and those matrices give the velocity; `jitter` is the NDC offset
    /// viewProj holds (TAA's), taken out of the velocity; `textureLodBias` biases the material
    /// textures' mips. draw() returns draw calls and adds drawn triangles to *triangles.
    void begin(const GpuScene& gpu, const glm::vec3& sky);
    int draw(const GpuScene& gpu, const glm::mat4& viewProj, const glm::mat4& prevViewProj, const DrawFilter& filter,
             long long* triangles, glm::vec2 jitter = glm::vec2(0.0f), float textureLodBias = 0.0f);
    void finish(const GpuScene& gpu);

    const gl::Framebuffer& target() const { return m_fb; }
    /// Bytes of the attachments as allocated (the G-buffer's memory figure).
    std::size_t bytes() const;
    /// CPU bytes: the instances' matrices kept for the velocity.
    std::size_t cpuBytes() const { return m_previousWorld.capacity() * sizeof(glm::mat4); }
    /// GPU bytes besides the attachments: last frame's matrices for the multi-draw batches.
    std::size_t bufferBytes() const { return m_previousWorldBuffer.capacity(); }

private:
    gl::Program m_program;
    gl::Framebuffer m_fb;
    std::vector<glm::mat4> m_previousWorld; ///< the instances' matrices at the last finish()
    bool m_previousKnown = false;           ///< m_previousWorld fits this frame's instance list
    gl::Buffer m_previousWorldBuffer;       ///< the same for multi-draw batches (mesh.vert)
    gl::BufferTexture m_previousWorldTexture;
};

} // namespace lucent
