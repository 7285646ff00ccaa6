#include "ForwardPass.h"

#include "DrawList.h"
#include "ShadowCubePass.h"

namespace lucent {

ForwardPass::ForwardPass(const std::filesystem::path& root)
    : m_program(gl::Program::graphics(root, "mesh.vert", "forward.frag"))
{
}

void ForwardPass::resize(int width, int height, bool gbuffer)
{
    if (m_fb.width() != width || m_fb.height() != height || m_gbuffer != gbuffer) {
        if (gbuffer)
            m_fb.create(width, height, {GL_RGBA16F, GL_RGBA16F, GL_RGBA8, GL_RGBA8}, GL_DEPTH_COMPONENT32F);
        else
            m_fb.create(width, height, {GL_RGBA16F}, GL_DEPTH_COMPONENT32F);
        m_gbuffer = gbuffer;
    }
}

void ForwardPass::bindLighting(const GpuScene& gpu, const glm::mat4& viewProj, const glm::vec3& cameraPos,
                               const ShadowPass* shadow, int shadowLight, bool ambient) const
{
    const RenderScene& s = gpu.scene();
    m_program.use();
    m_program.set("uViewProj", viewProj);
    m_program.set("uCameraPos", cameraPos);
    m_program.set("uSkyAmbient", s.skyAmbient);
    m_program.set("uGroundAmbient", s.groundAmbient);
    m_program.set("uAmbient", ambient ? 1 : 0);
    m_program.set("uLightCount", int(s.lights.size()));
    gpu.lights().bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    ShadowPass::bindLookup(shadow, m_program, shadowLight);
    ShadowCubePass::bindLookup(m_pointShadows, m_program);
}

int ForwardPass::renderOpaque(const GpuScene& gpu, const glm::mat4& view, const glm::mat4& proj,
                              const glm::vec3& cameraPos, const ShadowPass* shadow, int shadowLight,
                              long long* triangles)
{
    m_fb.bind();
    const RenderScene& s = gpu.scene();
    const float clear[4] = {s.skyAmbient.r, s.skyAmbient.g, s.skyAmbient.b, 1.0f}; // the sky behind everything
    glClearNamedFramebufferfv(m_fb.id(), GL_COLOR, 0, clear);
    if (m_gbuffer) {
        const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        for (int i = 1; i <= 3; ++i)
            glClearNamedFramebufferfv(m_fb.id(), GL_COLOR, i, zero);
    }
    const float one = 1.0f;
    glClearNamedFramebufferfv(m_fb.id(), GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);

    m_viewProj = proj * view;
    m_shadow = shadow;
    m_shadowLight = shadowLight;
    bindLighting(gpu, m_viewProj, cameraPos, shadow, shadowLight, !m_gbuffer);
    DrawFilter opaque;
    opaque.blended = false;
    return drawScene(gpu, m_program, opaque, triangles);
}

int ForwardPass::renderBlended(const GpuScene& gpu, const glm::vec3& cameraPos, long long* triangles)
{
    // Blended surfaces last, back to front, without writing depth; they keep the ambient term
    // (the G-buffer describes the opaque surface behind them) and write colour only.
    m_fb.bind();
    if (m_gbuffer) {
        const GLenum colourOnly[4] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE, GL_NONE};
        glNamedFramebufferDrawBuffers(m_fb.id(), 4, colourOnly);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    bindLighting(gpu, m_viewProj, cameraPos, m_shadow, m_shadowLight, true);
    DrawFilter blended;
    blended.opaque = false;
    int calls = drawScene(gpu, m_program, blended, triangles, &cameraPos);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    if (m_gbuffer) {
        const GLenum all[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
        glNamedFramebufferDrawBuffers(m_fb.id(), 4, all);
    }
    return calls;
}

} // namespace lucent
