#include "Buffer.h"

#include <algorithm>

namespace lucent::gl {

void Buffer::upload(const void* data, std::size_t bytes)
{
    const bool shrink = m_capacity > kKeepBytes && bytes < m_capacity / 4;
    if (bytes > m_capacity || !m_handle || shrink) {
        std::size_t cap = bytes;
        if (m_handle && !shrink)
            cap = std::max(bytes, m_capacity + m_capacity / 2);
        cap = std::max(cap, kMinBytes);
        GLuint id = 0;
        glCreateBuffers(1, &id);
        glNamedBufferStorage(id, GLsizeiptr(cap), nullptr, GL_DYNAMIC_STORAGE_BIT);
        m_handle = GlHandle<deleteBuffer>(id);
        m_capacity = cap;
    }
    if (bytes)
        glNamedBufferSubData(m_handle.id(), 0, GLsizeiptr(bytes), data);
    m_size = bytes;
}

void Buffer::bindBase(GLenum target, GLuint index) const
{
    glBindBufferBase(target, index, m_handle.id());
}

} // namespace lucent::gl
