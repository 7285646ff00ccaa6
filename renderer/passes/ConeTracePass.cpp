#include "ConeTracePass.h"

#include <algorithm>

namespace lucent {

ConeTracePass::ConeTracePass(const std::filesystem::path& root)
    : m_trace(gl::Program::compute(root, "cone_trace.comp")), m_composite(gl::Program::compute(root, "cone_composite.comp"))
{
}

void ConeTracePass::render(const GbufferPass& gbuffer, const VoxelizePass& voxels, const glm::mat4& viewProj,
                           const glm::vec3& cameraPos, const glm::vec3& sky, int scale)
{
    const gl::Framebuffer& fb = gbuffer.target();
    const int w = fb.width(), h = fb.height();
    scale = std::clamp(scale, 1, 4);
    const int tw = (w + scale - 1) / scale, th = (h + scale - 1) / scale;
    if (m_indirect.width() != w || m_indirect.height() != h || m_indirect.id() == 0)
        m_indirect.create2D(GL_RGBA16F, w, h, 1);
    if (m_diffuseLight.width() != tw || m_diffuseLight.height() != th || m_diffuseLight.id() == 0) {
        m_diffuseLight.create2D(GL_RGBA16F, tw, th, 1);
        m_specularLight.create2D(GL_RGBA16F, tw, th, 1);
    }
    const VoxelGridLayout& g = voxels.layout();
    if (g.empty())
        return;
    // The colour target was written as a render target; the G-buffer is read as textures.
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const glm::mat4 inverse = glm::inverse(viewProj);
    fb.depth().bind(1);
    fb.color(GbufferPass::NormalRoughness).bind(2);
    fb.color(GbufferPass::DiffuseAo).bind(3);
    fb.color(GbufferPass::Specular).bind(4);
    for (const gl::Program* p : {&m_trace, &m_composite}) {
        p->use();
        p->set("uInvViewProj", inverse);
        p->set("uCameraPos", cameraPos);
        glUniform2i(p->location("uSize"), w, h);
        glUniform2i(p->location("uTraceSize"), tw, th);
        p->set("uScale", scale);
        if (p == &m_trace) {
            p->set("uGridMin", g.min);
            p->set("uGridMax", g.max);
            p->set("uVoxelSize", g.voxelSize);
            p->set("uSkyRadiance", sky);
            p->set("uUseAnisotropic", g.anisotropic ? 1 : 0);
            voxels.grid().bind(0);
            if (g.anisotropic)
                for (int d = 0; d < 6; ++d)
                    voxels.anisotropic(d).bind(GLuint(5 + d));
            glBindImageTexture(0, m_diffuseLight.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glBindImageTexture(1, m_specularLight.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glDispatchCompute(GLuint((tw + 7) / 8), GLuint((th + 7) / 8), 1);
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        } else {
            m_diffuseLight.bind(5);
            m_specularLight.bind(6);
            glBindImageTexture(0, fb.color(0).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
            glBindImageTexture(1, m_indirect.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
        }
    }
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
