#pragma once
#include "GpuScene.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"

#include <filesystem>

namespace lucent {

/// Directional-light shadow map: an orthographic depth render fitted to the scene's bounds.
class ShadowPass
{
public:
    explicit ShadowPass(const std::filesystem::path& shaderRoot);
    /// Renders the map for `lightIndex` (a directional light). Returns draw calls.
    int render(const GpuScene& gpu, int lightIndex, int size);

    const glm::mat4& viewProj() const { return m_viewProj; }
    float worldTexel() const { return m_worldTexel; }
    const gl::Texture& depth() const { return m_fb.depth(); }
    std::size_t gpuBytes() const { return m_fb.bytes(); }
    /// Gives the map back (no directional light, or no shadows); render() allocates it again.
    void release() { m_fb = gl::Framebuffer(); }
    /// Sets shadow.glsl's uniforms on `program` (in use) and binds the map to unit 5; a null
    /// pass sets uShadowLight to -1 (no shadowed light). Lookups take positions relative to
    /// `origin` (the camera, or a point near what is drawn).
    static void bindLookup(const ShadowPass* shadow, const gl::Program& program, int shadowLight,
                           const glm::vec3& origin);

private:
    gl::Program m_program;
    gl::Framebuffer m_fb;
    glm::mat4 m_viewProj{1.0f};
    float m_worldTexel = 0.0f;
};

} // namespace lucent
