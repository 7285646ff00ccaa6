#pragma once
// A buffer seen as a texture (GL_TEXTURE_BUFFER, RGBA32F texels): how the vertex stage reads
// per-draw matrices. Every GL 4.5 implementation reads buffer textures in the vertex stage,
// where shader storage buffers there are optional (GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS may be 0).
#include "Buffer.h"
#include "GlHandle.h"

namespace lucent::gl {

class BufferTexture
{
public:
    /// Views `buffer`'s storage; again after an upload that reallocated it (a new name).
    void attach(const Buffer& buffer);
    void bind(GLuint unit) const { glBindTextureUnit(unit, m_handle.id()); }
    GLuint id() const { return m_handle.id(); }

private:
    GlHandle<deleteTexture> m_handle;
    GLuint m_buffer = 0;
    std::size_t m_size = 0;
};

} // namespace lucent::gl
