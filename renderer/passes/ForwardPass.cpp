#include "ForwardPass.h"

#include "DrawList.h"

namespace lucent {

ForwardPass::ForwardPass(const std::filesystem::path& root)
    : m_program(gl::Program::graphics(root, "mesh.vert", "forward.frag"))
{
}

void ForwardPass::resize(int width, int height)
{
    if (m_fb.width() != width || m_fb.height() != height)
        m_fb.create(width, height, {GL_RGBA16F}, GL_DEPTH_COMPONENT32F);
}

int ForwardPass::render(const GpuScene& gpu, const glm::mat4& view, const glm::mat4& proj,
                        const glm::vec3& cameraPos, const ShadowPass* shadow, int shadowLight,
                        long long* triangles)
{
    m_fb.bind();
    const RenderScene& s = gpu.scene();
    const float clear[4] = {s.skyAmbient.r, s.skyAmbient.g, s.skyAmbient.b, 1.0f}; // the sky behind everything
    glClearNamedFramebufferfv(m_fb.id(), GL_COLOR, 0, clear);
    const float one = 1.0f;
    glClearNamedFramebufferfv(m_fb.id(), GL_DEPTH, 0, &one);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);

    m_program.use();
    m_program.set("uViewProj", proj * view);
    m_program.set("uCameraPos", cameraPos);
    m_program.set("uSkyAmbient", s.skyAmbient);
    m_program.set("uGroundAmbient", s.groundAmbient);
    m_program.set("uLightCount", int(s.lights.size()));
    gpu.lights().bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    m_program.set("uShadowLight", shadow ? shadowLight : -1);
    if (shadow) {
        m_program.set("uShadowViewProj", shadow->viewProj());
        m_program.set("uShadowWorldTexel", shadow->worldTexel());
        shadow->depth().bind(5);
    }

    DrawFilter opaque;
    opaque.blended = false;
    int calls = drawScene(gpu, m_program, opaque, triangles);

    // Blended surfaces last, back to front, without writing depth.
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    DrawFilter blended;
    blended.opaque = false;
    calls += drawScene(gpu, m_program, blended, triangles, &cameraPos);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    return calls;
}

} // namespace lucent
