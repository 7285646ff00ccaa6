#pragma once
#include "GpuScene.h"
#include "ShadowPass.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"

namespace lucent {

/// PBR shading of the scene into a linear RGBA16F target with depth.
class ForwardPass
{
public:
    explicit ForwardPass(const std::filesystem::path& shaderRoot);
    void resize(int width, int height);
    /// shadowLight: index of the shadowed directional light or -1.
    int render(const GpuScene& gpu, const glm::mat4& view, const glm::mat4& proj, const glm::vec3& cameraPos,
               const ShadowPass* shadow, int shadowLight, long long* triangles);

    const gl::Framebuffer& target() const { return m_fb; }
    const gl::Program& program() const { return m_program; }

private:
    gl::Program m_program;
    gl::Framebuffer m_fb;
};

} // namespace lucent
