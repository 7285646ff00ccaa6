#include "TaaPass.h"

#include <glm/gtc/matrix_transform.hpp>

namespace lucent {

namespace {
/// The radical inverse of i in `base`: the Halton sequence's i-th value, in [0, 1).
float halton(int i, int base)
{
    float f = 1.0f, r = 0.0f;
    for (; i > 0; i /= base) {
        f /= float(base);
        r += f * float(i % base);
    }
    return r;
}
} // namespace

TaaPass::TaaPass(const std::filesystem::path& root)
    : m_resolve(gl::Program::compute(root, "taa_resolve.comp")), m_store(gl::Program::compute(root, "taa_store.comp"))
{
}

glm::vec2 TaaPass::jitterPixels() const
{
    // Halton from index 1 ((0.5, 1/3) first) shifted by -0.5; position 0 of the cycle is the
    // pixel centre itself.
    if (m_index == 0)
        return glm::vec2(0.0f);
    return {halton(m_index, 2) - 0.5f, halton(m_index, 3) - 0.5f};
}

glm::vec2 TaaPass::jitterNdc(int width, int height) const
{
    const glm::vec2 p = jitterPixels();
    return {2.0f * p.x / float(width), 2.0f * p.y / float(height)};
}

void TaaPass::restart()
{
    m_hasHistory = false;
    m_index = 0;
}

void TaaPass::release()
{
    m_history[0] = {};
    m_history[1] = {};
    restart();
}

void TaaPass::resolve(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::mat4& prevViewProj)
{
    const gl::Framebuffer& fb = gbuffer.target();
    const int w = fb.width(), h = fb.height();
    if (m_history[0].width() != w || m_history[0].height() != h || m_history[0].id() == 0) {
        for (gl::Texture& t : m_history) {
            t = {};
            t.create2D(GL_RGBA16F, w, h, 1);
            t.setFilter(GL_LINEAR, GL_LINEAR);
            t.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        }
        m_hasHistory = false; // a new size: nothing to reproject
    }
    const int previous = m_current, next = 1 - m_current;
    // In double: both matrices hold the camera's position in big terms that cancel.
    const glm::mat4 reproject = glm::mat4(glm::dmat4(prevViewProj) * glm::inverse(glm::dmat4(viewProj)));
    auto dispatch = [&] {
        glDispatchCompute(GLuint((w + 7) / 8), GLuint((h + 7) / 8), 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    };
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_resolve.use();
    glUniform2i(m_resolve.location("uSize"), w, h);
    m_resolve.set("uHasHistory", m_hasHistory ? 1 : 0);
    m_resolve.set("uMaxFrames", float(kSequenceLength));
    m_resolve.set("uReproject", reproject);
    fb.color(GbufferPass::Color).bind(1);
    m_history[previous].bind(2);
    fb.depth().bind(3);
    fb.color(GbufferPass::VelocityNormal).bind(4);
    glBindImageTexture(0, m_history[next].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    dispatch();

    m_store.use();
    glUniform2i(m_store.location("uSize"), w, h);
    m_history[next].bind(2);
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    dispatch();

    m_current = next;
    m_hasHistory = true;
    m_index = (m_index + 1) % kSequenceLength;
}

} // namespace lucent
