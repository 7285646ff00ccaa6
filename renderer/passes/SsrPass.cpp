#include "SsrPass.h"

#include "CameraRelative.h"

#include <algorithm>

namespace lucent {

SsrPass::SsrPass(const std::filesystem::path& root)
    : m_hierarchical(gl::Program::compute(root, "ssr.comp")),
      m_linear(gl::Program::compute(root, "ssr.comp", "#define LINEAR_MARCH 1")), m_nearest(root, HiZPass::Reduction::Nearest)
{
}

void SsrPass::render(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::vec3& cameraPos, float maxDistance,
                     float maxRoughness, const gl::Texture* coneSpecular, const glm::vec3& skyAmbient,
                     const glm::vec3& groundAmbient, bool hierarchical)
{
    const gl::Framebuffer& fb = gbuffer.target();
    const int w = fb.width(), h = fb.height();
    if (m_lit.width() != w || m_lit.height() != h || m_lit.id() == 0) {
        m_lit = {};
        m_lit.create2D(GL_RGBA16F, w, h, 1);
        m_lit.setFilter(GL_LINEAR, GL_LINEAR);
        m_lit.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    }
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT);
    // The rays read the image as lit so far while each pixel adds its reflection to its own.
    glCopyImageSubData(fb.color(GbufferPass::Color).id(), GL_TEXTURE_2D, 0, 0, 0, 0, m_lit.id(), GL_TEXTURE_2D, 0, 0, 0, 0, w,
                       h, 1);
    if (hierarchical)
        m_nearest.build(fb.depth());
    else
        m_nearest.release();
    const gl::Program& program = hierarchical ? m_hierarchical : m_linear;
    // In double: viewProj holds the camera's position in big terms that cancel nearby.
    const glm::dmat4 relative = relativeTo(viewProj, cameraPos);
    program.use();
    program.set("uViewProjRelative", glm::mat4(relative));
    program.set("uInvViewProjRelative", glm::mat4(glm::inverse(relative)));
    glUniform2i(program.location("uSize"), w, h);
    program.set("uMaxDistance", std::max(maxDistance, 1e-3f));
    program.set("uMaxRoughness", std::clamp(maxRoughness, 0.01f, 1.0f));
    program.set("uVxgi", coneSpecular ? 1 : 0);
    program.set("uSkyAmbient", skyAmbient);
    program.set("uGroundAmbient", groundAmbient);
    fb.depth().bind(1);
    fb.color(GbufferPass::NormalRoughness).bind(2);
    fb.color(GbufferPass::DiffuseAo).bind(3);
    fb.color(GbufferPass::Specular).bind(4);
    fb.color(GbufferPass::Emissive).bind(5);
    m_lit.bind(6);
    (coneSpecular ? *coneSpecular : m_lit).bind(7);
    if (hierarchical)
        m_nearest.bind(8);
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
    glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
