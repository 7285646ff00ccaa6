#include "Buffer.h"

namespace lucent::gl {

void Buffer::upload(const void* data, std::size_t bytes)
{
    if (bytes > m_capacity || !m_handle) {
        std::size_t cap = 256;
        while (cap < bytes)
            cap *= 2;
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
