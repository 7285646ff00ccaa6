#pragma once
#include "GlHandle.h"

#include <cstddef>
#include <vector>

namespace lucent::gl {

/// Immutable-storage GL buffer (DSA). Re-allocates only when the data outgrows it, so edits that
/// keep the size (material factors, transforms) are a plain sub-data upload.
class Buffer
{
public:
    /// Uploads `bytes` bytes; grows the storage to the next power of two when needed.
    void upload(const void* data, std::size_t bytes);
    template <class T>
    void upload(const std::vector<T>& v) { upload(v.data(), v.size() * sizeof(T)); }

    GLuint id() const { return m_handle.id(); }
    std::size_t size() const { return m_size; }
    std::size_t capacity() const { return m_capacity; }
    void bindBase(GLenum target, GLuint index) const;

private:
    GlHandle<deleteBuffer> m_handle;
    std::size_t m_size = 0;
    std::size_t m_capacity = 0;
};

} // namespace lucent::gl
