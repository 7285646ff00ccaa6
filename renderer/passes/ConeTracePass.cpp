#include "ConeTracePass.h"

namespace lucent {

ConeTracePass::ConeTracePass(const std::filesystem::path& root) : m_program(gl::Program::compute(root, "cone_trace.comp")) {}

void ConeTracePass::render(const ForwardPass& forward, const VoxelizePass& voxels, const glm::mat4& viewProj,
                           const glm::vec3& cameraPos, const glm::vec3& sky)
{
    const gl::Framebuffer& fb = forward.target();
    const int w = fb.width(), h = fb.height();
    if (m_indirect.width() != w || m_indirect.height() != h || m_indirect.id() == 0)
        m_indirect.create2D(GL_RGBA16F, w, h, 1);
    const VoxelGridLayout& g = voxels.layout();
    if (g.empty() || !forward.hasGbuffer())
        return;
    // The colour target was written as a render target; the G-buffer is read as textures.
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_program.use();
    m_program.set("uGridMin", g.min);
    m_program.set("uGridMax", g.max);
    m_program.set("uVoxelSize", g.voxelSize);
    m_program.set("uSkyRadiance", sky);
    m_program.set("uInvViewProj", glm::inverse(viewProj));
    m_program.set("uCameraPos", cameraPos);
    glUniform2i(m_program.location("uSize"), w, h);
    voxels.grid().bind(0);
    m_program.set("uUseAnisotropic", g.anisotropic ? 1 : 0);
    if (g.anisotropic)
        for (int d = 0; d < 6; ++d)
            voxels.anisotropic(d).bind(GLuint(5 + d));
    fb.depth().bind(1);
    fb.color(1).bind(2);
    fb.color(2).bind(3);
    fb.color(3).bind(4);
    glBindImageTexture(0, fb.color(0).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
    glBindImageTexture(1, m_indirect.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
