#include "TaaPass.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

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
    : m_resolve(gl::Program::compute(root, "taa_resolve.comp")), m_store(gl::Program::compute(root, "taa_store.comp")),
      m_upscale(gl::Program::compute(root, "taa_upscale.comp"))
{
}

void TaaPass::setScale(float scale)
{
    const float s = std::clamp(scale, 0.25f, 1.0f);
    const int length = std::clamp(int(std::lround(float(kSequenceLength) / (s * s))), kSequenceLength, kMaxSequenceLength);
    if (length != m_length) {
        m_length = length;
        restart();
    }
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
    m_lastStill = false;
    m_index = 0;
}

void TaaPass::release()
{
    m_history[0] = {};
    m_history[1] = {};
    restart();
}

void TaaPass::resolve(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::mat4& prevViewProj, int outWidth,
                      int outHeight, bool still)
{
    const gl::Framebuffer& fb = gbuffer.target();
    const int w = outWidth, h = outHeight;
    const bool upscale = fb.width() != w || fb.height() != h;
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
    fb.color(GbufferPass::Color).bind(1);
    m_history[previous].bind(2);
    fb.depth().bind(3);
    fb.color(GbufferPass::VelocityNormal).bind(4);
    glBindImageTexture(0, m_history[next].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    // A view that has just stopped: its history is the motion's (clipped, luma-weighted, and
    // for the upscaler blurred by the wide kernel), capped at a whole cycle's weight. Left so,
    // it would hold 40% of the still average after the cycle (test_taa: RMSE 0.0174 against
    // 0.0114 for a view still from the start). It counts as one frame instead.
    const bool stillStarts = still && !m_lastStill;
    m_lastStill = still;
    if (upscale) {
        m_upscale.use();
        glUniform2i(m_upscale.location("uSize"), w, h);
        glUniform2i(m_upscale.location("uInputSize"), fb.width(), fb.height());
        m_upscale.set("uJitter", jitterPixels());
        m_upscale.set("uHasHistory", m_hasHistory ? 1 : 0);
        // About 0.36 of a centred sample's weight reaches a pixel per frame at scale 1/2 (the
        // moving view's kernel): the cap holds most of a cycle's samples. A still frame's
        // narrower kernel gives about 0.1 a frame: one frame's worth.
        const float cap = 0.4f * float(m_length), oneStillFrame = 0.1f;
        m_upscale.set("uMaxWeight", cap);
        m_upscale.set("uHeldLimit", stillStarts ? oneStillFrame : cap);
        m_upscale.set("uReproject", reproject);
        m_upscale.set("uStill", still ? 1 : 0);
        dispatch();
        m_current = next;
        m_hasHistory = true;
        m_index = (m_index + 1) % m_length;
        return;
    }
    m_resolve.use();
    glUniform2i(m_resolve.location("uSize"), w, h);
    m_resolve.set("uHasHistory", m_hasHistory ? 1 : 0);
    m_resolve.set("uMaxFrames", float(kSequenceLength));
    m_resolve.set("uHistoryFrames", stillStarts ? 1.0f : float(kSequenceLength));
    m_resolve.set("uReproject", reproject);
    m_resolve.set("uStill", still ? 1 : 0);
    dispatch();

    m_store.use();
    glUniform2i(m_store.location("uSize"), w, h);
    m_history[next].bind(2);
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    dispatch();

    m_current = next;
    m_hasHistory = true;
    m_index = (m_index + 1) % m_length;
}

} // namespace lucent
