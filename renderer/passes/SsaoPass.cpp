#include "SsaoPass.h"

#include "CameraRelative.h"

#include <algorithm>

namespace lucent {

SsaoPass::SsaoPass(const std::filesystem::path& root)
    : m_estimate(gl::Program::compute(root, "ssao.comp")), m_apply(gl::Program::compute(root, "ssao_apply.comp"))
{
}

void SsaoPass::render(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::vec3& cameraPos, float radius,
                      float intensity)
{
    const gl::Framebuffer& fb = gbuffer.target();
    const int w = fb.width(), h = fb.height();
    if (m_rawAo.width() != w || m_rawAo.height() != h || m_rawAo.id() == 0) {
        m_rawAo = {};
        m_rawAo.create2D(GL_R16F, w, h, 1);
    }
    // Relative to the camera, in double, as the lighting pass does: precise far from the origin.
    const glm::dmat4 relative = relativeTo(viewProj, cameraPos);
    const glm::mat4 inverse = glm::mat4(glm::inverse(relative));
    // The projection's y scale, recovered from viewProj: a unit length at distance 1 covers
    // |P[1][1]| * h / 2 pixels. The view's rows are orthonormal, so row 1 of viewProj (xyz) is
    // P[1][1] times a unit vector.
    const float yScale = glm::length(glm::vec3(viewProj[0][1], viewProj[1][1], viewProj[2][1]));
    auto dispatch = [&] {
        glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    };
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    fb.depth().bind(1);
    fb.color(GbufferPass::VelocityNormal).bind(2);
    m_estimate.use();
    m_estimate.set("uInvViewProjRelative", inverse);
    glUniform2i(m_estimate.location("uSize"), w, h);
    m_estimate.set("uRadius", std::max(radius, 1e-4f));
    m_estimate.set("uIntensity", std::max(intensity, 0.0f));
    m_estimate.set("uProjScale", yScale * float(h) * 0.5f);
    // Wider disks than a fifth of the image skip too much of it between samples to mean much.
    m_estimate.set("uMaxPixels", 0.2f * float(std::max(w, h)));
    glBindImageTexture(0, m_rawAo.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R16F);
    dispatch();

    m_apply.use();
    m_apply.set("uInvViewProjRelative", inverse);
    glUniform2i(m_apply.location("uSize"), w, h);
    m_rawAo.bind(2);
    glBindImageTexture(0, fb.color(GbufferPass::DiffuseAo).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
    dispatch();
}

} // namespace lucent
