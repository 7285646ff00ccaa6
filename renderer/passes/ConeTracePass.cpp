#include "ConeTracePass.h"

#include <algorithm>
#include <cmath>

namespace lucent {

ConeTracePass::ConeTracePass(const std::filesystem::path& root)
    : m_trace(gl::Program::compute(root, "cone_trace.comp")), m_temporal(gl::Program::compute(root, "cone_temporal.comp")),
      m_composite(gl::Program::compute(root, "cone_composite.comp"))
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
        for (int i = 0; i < 2; ++i) {
            m_historyDiffuse[i].create2D(GL_RGBA16F, tw, th, 1);
            m_historySpecular[i].create2D(GL_RGBA16F, tw, th, 1);
        }
        m_historyValid = false;
    }
    const VoxelGridLayout& g = voxels.layout();
    if (g.empty())
        return;
    // New voxels are new light: what the history holds no longer applies.
    if (voxels.generation() != m_voxelGeneration) {
        m_voxelGeneration = voxels.generation();
        m_historyValid = false;
    }
    const bool temporal = m_temporalFrames > 1;
    if (!temporal)
        m_historyValid = false;
    // Jitter from a low-discrepancy sequence: frame k turns the cones by k times the golden
    // ratio of the 72 degrees between neighbours and moves their first sample by k times the
    // golden ratio of a step (wrapped to -0.5..0.5), so any run of frames covers both evenly.
    const float golden = 0.618034f;
    const float k = temporal ? float(m_frame % 64u) : 0.0f;
    const float rotation = temporal ? 6.2831853f / 5.0f * std::fmod(k * golden, 1.0f) : 0.0f;
    const float stepJitter = temporal ? std::fmod(0.5f + k * golden * 1.6180340f, 1.0f) - 0.5f : 0.0f;
    // The colour target was written as a render target; the G-buffer is read as textures.
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    const glm::mat4 inverse = glm::inverse(viewProj);
    fb.depth().bind(1);
    fb.color(GbufferPass::NormalRoughness).bind(2);
    fb.color(GbufferPass::DiffuseAo).bind(3);
    fb.color(GbufferPass::Specular).bind(4);
    const int previous = m_current;
    const int next = temporal ? 1 - m_current : m_current;
    for (const gl::Program* p : {&m_trace, &m_temporal, &m_composite}) {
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
            p->set("uConeRotation", rotation);
            p->set("uConeStepJitter", stepJitter);
            voxels.grid().bind(0);
            if (g.anisotropic)
                for (int d = 0; d < 6; ++d)
                    voxels.anisotropic(d).bind(GLuint(5 + d));
            glBindImageTexture(0, m_diffuseLight.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glBindImageTexture(1, m_specularLight.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glDispatchCompute(GLuint((tw + 7) / 8), GLuint((th + 7) / 8), 1);
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        } else if (p == &m_temporal) {
            if (!temporal)
                continue;
            fb.color(GbufferPass::VelocityNormal).bind(2);
            m_diffuseLight.bind(5);
            m_specularLight.bind(6);
            m_historyDiffuse[previous].bind(7);
            m_historySpecular[previous].bind(8);
            p->set("uPrevCameraPos", m_prevCameraPos);
            p->set("uMaxFrames", m_temporalFrames);
            p->set("uHistoryValid", m_historyValid ? 1 : 0);
            glBindImageTexture(0, m_historyDiffuse[next].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glBindImageTexture(1, m_historySpecular[next].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glDispatchCompute(GLuint((tw + 7) / 8), GLuint((th + 7) / 8), 1);
            glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
            fb.color(GbufferPass::NormalRoughness).bind(2);
        } else {
            (temporal ? m_historyDiffuse[next] : m_diffuseLight).bind(5);
            (temporal ? m_historySpecular[next] : m_specularLight).bind(6);
            glBindImageTexture(0, fb.color(0).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
            glBindImageTexture(1, m_indirect.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
            glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
        }
    }
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_current = next;
    m_historyValid = temporal;
    m_prevCameraPos = cameraPos;
    ++m_frame;
}

std::size_t ConeTracePass::gpuBytes() const
{
    std::size_t n = m_indirect.bytes() + m_diffuseLight.bytes() + m_specularLight.bytes();
    for (int i = 0; i < 2; ++i)
        n += m_historyDiffuse[i].bytes() + m_historySpecular[i].bytes();
    return n;
}

void ConeTracePass::release()
{
    for (gl::Texture* t : {&m_indirect, &m_diffuseLight, &m_specularLight, &m_historyDiffuse[0], &m_historyDiffuse[1],
                           &m_historySpecular[0], &m_historySpecular[1]})
        *t = gl::Texture();
    m_historyValid = false;
}

int ConeTracePass::accumulatedFrames() const
{
    if (!m_historyValid || m_historySpecular[m_current].id() == 0)
        return m_temporalFrames > 1 ? 0 : 1;
    const gl::Texture& t = m_historySpecular[m_current];
    float texel[4] = {0, 0, 0, 0};
    glGetTextureSubImage(t.id(), 0, t.width() / 2, t.height() / 2, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof(texel), texel);
    return int(texel[3] + 0.5f);
}

} // namespace lucent
