#pragma once
// Move-only ownership of a GL object name; each wrapper passes the matching delete function.
#include <glad/gl.h>

#include <utility>

namespace lucent::gl {

template <void (*Delete)(GLuint)>
class GlHandle
{
public:
    GlHandle() = default;
    explicit GlHandle(GLuint id) : m_id(id) {}
    ~GlHandle() { reset(); }
    GlHandle(GlHandle&& o) noexcept : m_id(std::exchange(o.m_id, 0)) {}
    GlHandle& operator=(GlHandle&& o) noexcept
    {
        if (this != &o) {
            reset();
            m_id = std::exchange(o.m_id, 0);
        }
        return *this;
    }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;

    GLuint id() const { return m_id; }
    explicit operator bool() const { return m_id != 0; }
    void reset()
    {
        if (m_id)
            Delete(m_id);
        m_id = 0;
    }

private:
    GLuint m_id = 0;
};

void deleteBuffer(GLuint id);
void deleteTexture(GLuint id);
void deleteFramebuffer(GLuint id);
void deleteProgram(GLuint id);
void deleteVertexArray(GLuint id);
void deleteSampler(GLuint id);

/// A new framebuffer object without attachments (DSA), owned.
GlHandle<deleteFramebuffer> createFramebuffer();

} // namespace lucent::gl
