#pragma once
#include "GlHandle.h"
#include "Texture.h"

#include <vector>

namespace lucent::gl {

/// A framebuffer that owns its attachments.
class Framebuffer
{
public:
    /// colorFormats empty = depth only (shadow maps); depthFormat 0 = no depth.
    void create(int width, int height, const std::vector<GLenum>& colorFormats, GLenum depthFormat);
    GLuint id() const { return m_handle.id(); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    const Texture& color(int i) const { return m_colors[i]; }
    const Texture& depth() const { return m_depth; }
    Texture& depth() { return m_depth; }
    /// Bytes of the attachments' storage.
    std::size_t bytes() const;
    void bind() const;

private:
    GlHandle<deleteFramebuffer> m_handle;
    std::vector<Texture> m_colors;
    Texture m_depth;
    int m_width = 0, m_height = 0;
};

} // namespace lucent::gl
