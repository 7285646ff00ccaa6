#include "BufferTexture.h"

namespace lucent::gl {

void BufferTexture::attach(const Buffer& buffer)
{
    if (!m_handle) {
        GLuint id = 0;
        glCreateTextures(GL_TEXTURE_BUFFER, 1, &id);
        m_handle = GlHandle<deleteTexture>(id);
    }
    if (m_buffer == buffer.id() && m_size == buffer.size())
        return;
    // The view covers the data uploaded, not the storage's spare capacity.
    glTextureBufferRange(m_handle.id(), GL_RGBA32F, buffer.id(), 0, GLsizeiptr(buffer.size()));
    m_buffer = buffer.id();
    m_size = buffer.size();
}

} // namespace lucent::gl
