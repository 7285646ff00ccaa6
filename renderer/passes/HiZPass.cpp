#include "HiZPass.h"

#include <algorithm>

namespace lucent {

namespace {
constexpr int kGroupSize = 8; // local_size_x and _y in hiz_build.comp
}

HiZPass::HiZPass(const std::filesystem::path& shaderRoot, Reduction reduction)
    : m_program(gl::Program::compute(shaderRoot, "hiz_build.comp", reduction == Reduction::Nearest ? "#define NEAREST 1" : ""))
{
}

void HiZPass::build(const gl::Texture& depth)
{
    const int w = std::max(depth.width(), 1), h = std::max(depth.height(), 1);
    if (m_pyramid.width() != w || m_pyramid.height() != h || m_pyramid.id() == 0) {
        m_pyramid.create2D(GL_R32F, w, h, 0);
        m_pyramid.setFilter(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
        m_pyramid.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    }
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    m_program.use();
    depth.bind(0);
    // The depth was written by draws: it must be complete before the first level reads it.
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
    int lw = w, lh = h;
    for (int level = 0; level < m_pyramid.levels(); ++level) {
        if (level > 0) {
            glBindImageTexture(0, m_pyramid.id(), level - 1, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
            lw = std::max(lw / 2, 1);
            lh = std::max(lh / 2, 1);
        }
        glBindImageTexture(1, m_pyramid.id(), level, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        m_program.set("uLevel", level);
        glDispatchCompute(GLuint((lw + kGroupSize - 1) / kGroupSize), GLuint((lh + kGroupSize - 1) / kGroupSize), 1);
        // The next level reads this one.
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    }
    glUseProgram(GLuint(previous));
}

} // namespace lucent
