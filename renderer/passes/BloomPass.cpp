#include "BloomPass.h"

#include <algorithm>

namespace lucent {

BloomPass::BloomPass(const std::filesystem::path& root)
    : m_down(gl::Program::compute(root, "bloom_down.comp")), m_up(gl::Program::compute(root, "bloom_up.comp"))
{
}

void BloomPass::allocate(int width, int height)
{
    m_levels.clear();
    m_width = width;
    m_height = height;
    int w = width / 2, h = height / 2;
    while (int(m_levels.size()) < kMaxLevels && w >= 2 && h >= 2) {
        gl::Texture t;
        t.create2D(GL_RGBA16F, w, h, 1);
        t.setFilter(GL_LINEAR, GL_LINEAR);
        t.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        m_levels.push_back(std::move(t));
        w /= 2;
        h /= 2;
    }
}

void BloomPass::render(const gl::Texture& hdr, float threshold)
{
    if (m_levels.empty() || hdr.width() != m_width || hdr.height() != m_height)
        allocate(hdr.width(), hdr.height());
    if (m_levels.empty())
        return; // an image under 4 pixels a side: nothing to bloom
    auto dispatch = [](const gl::Texture& target) {
        glDispatchCompute(GLuint((target.width() + 7) / 8), GLuint((target.height() + 7) / 8), 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    };
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_down.use();
    m_down.set("uThreshold", std::max(threshold, 0.0f));
    // The HDR target samples with its own filter; the chain's levels are linear and clamped.
    for (std::size_t i = 0; i < m_levels.size(); ++i) {
        const gl::Texture& source = i == 0 ? hdr : m_levels[i - 1];
        m_down.set("uFirst", i == 0 ? 1 : 0);
        source.bind(0);
        glBindImageTexture(0, m_levels[i].id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        dispatch(m_levels[i]);
    }
    m_up.use();
    for (std::size_t i = m_levels.size() - 1; i > 0; --i) {
        m_levels[i].bind(0);
        glBindImageTexture(0, m_levels[i - 1].id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
        dispatch(m_levels[i - 1]);
    }
}

std::size_t BloomPass::gpuBytes() const
{
    std::size_t n = 0;
    for (const gl::Texture& t : m_levels)
        n += t.bytes();
    return n;
}

} // namespace lucent
