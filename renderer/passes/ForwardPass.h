#pragma once
#include "GpuScene.h"
#include "ShadowPass.h"
#include "gl/Framebuffer.h"
#include "gl/Program.h"

namespace lucent {

class ShadowCubePass;

/// PBR shading of the scene into a linear RGBA16F target with depth. With a G-buffer (VXGI on)
/// the opaque surfaces also write attachments 1-3 for ConeTracePass: shading normal and
/// roughness (RGBA16F), the colours diffuse and specular indirect light are multiplied by
/// (RGBA8 each), and leave the ambient term out; blended surfaces keep it and write colour only.
class ForwardPass
{
public:
    explicit ForwardPass(const std::filesystem::path& shaderRoot);
    void resize(int width, int height, bool gbuffer = false);
    bool hasGbuffer() const { return m_gbuffer; }
    /// shadowLight: index of the shadowed directional light or -1. Opaque and masked surfaces,
    /// then the blended ones back to front: VXGI's cone tracing runs between the two.
    int renderOpaque(const GpuScene& gpu, const glm::mat4& view, const glm::mat4& proj, const glm::vec3& cameraPos,
                     const ShadowPass* shadow, int shadowLight, long long* triangles);
    int renderBlended(const GpuScene& gpu, const glm::vec3& cameraPos, long long* triangles);

    const gl::Framebuffer& target() const { return m_fb; }
    const gl::Program& program() const { return m_program; }

    /// Point and spot light shadows to look up (null: none); ShadowCubePass renders them first.
    void setPointShadows(const ShadowCubePass* cubes) { m_pointShadows = cubes; }

private:
    void bindLighting(const GpuScene& gpu, const glm::mat4& viewProj, const glm::vec3& cameraPos, const ShadowPass* shadow,
                      int shadowLight, bool ambient) const;

    gl::Program m_program;
    gl::Framebuffer m_fb;
    bool m_gbuffer = false;
    glm::mat4 m_viewProj{1.0f};
    const ShadowPass* m_shadow = nullptr;
    int m_shadowLight = -1;
    const ShadowCubePass* m_pointShadows = nullptr;
};

} // namespace lucent
