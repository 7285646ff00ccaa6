#include "Framebuffer.h"

#include <stdexcept>
#include <string>

namespace lucent::gl {

void Framebuffer::create(int width, int height, const std::vector<GLenum>& colorFormats,
                         GLenum depthFormat)
{
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    m_handle = GlHandle<deleteFramebuffer>(id);
    m_width = width;
    m_height = height;
    m_colors.clear();
    m_colors.resize(colorFormats.size());
    std::vector<GLenum> drawBuffers;
    for (std::size_t i = 0; i < colorFormats.size(); ++i) {
        m_colors[i].create2D(colorFormats[i], width, height, 1);
        glNamedFramebufferTexture(id, GLenum(GL_COLOR_ATTACHMENT0 + i), m_colors[i].id(), 0);
        drawBuffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    }
    if (depthFormat) {
        m_depth.create2D(depthFormat, width, height, 1);
        glNamedFramebufferTexture(id, GL_DEPTH_ATTACHMENT, m_depth.id(), 0);
    }
    if (drawBuffers.empty())
        glNamedFramebufferDrawBuffer(id, GL_NONE);
    else
        glNamedFramebufferDrawBuffers(id, GLsizei(drawBuffers.size()), drawBuffers.data());
    GLenum status = glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("framebuffer incomplete: 0x" + std::to_string(status));
}

std::size_t Framebuffer::bytes() const
{
    std::size_t n = m_depth.bytes();
    for (const Texture& c : m_colors)
        n += c.bytes();
    return n;
}

void Framebuffer::bind() const
{
    glBindFramebuffer(GL_FRAMEBUFFER, m_handle.id());
    glViewport(0, 0, m_width, m_height);
}

} // namespace lucent::gl
