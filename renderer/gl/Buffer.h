#pragma once
#include "GlHandle.h"

#include <cstddef>
#include <vector>

namespace lucent::gl {

/// Immutable-storage GL buffer (DSA). Re-allocates only when the data outgrows it (or shrinks
/// far below it), so edits that keep the size (material factors, transforms) are a plain
/// sub-data upload.
class Buffer
{
public:
    /// Storage below this is never given back: not worth a reallocation.
    static constexpr std::size_t kMinBytes = 256;
    static constexpr std::size_t kKeepBytes = 64 * 1024;

    /// Uploads `bytes` bytes. The first allocation is exactly as large as the data (a scene's
    /// geometry is uploaded once and kept: a power-of-two round-up would waste up to half of
    /// it); data that outgrows the storage grows it by half again (lines uploaded every frame
    /// do not reallocate every frame); data under a quarter of a storage over kKeepBytes gets
    /// storage of its own size (a small scene after a large one).
    void upload(const void* data, std::size_t bytes);
    template <class T>
    void upload(const std::vector<T>& v) { upload(v.data(), v.size() * sizeof(T)); }

    GLuint id() const { return m_handle.id(); }
    std::size_t size() const { return m_size; }
    /// Bytes of GL storage allocated (what the memory report counts).
    std::size_t capacity() const { return m_capacity; }
    void bindBase(GLenum target, GLuint index) const;

private:
    GlHandle<deleteBuffer> m_handle;
    std::size_t m_size = 0;
    std::size_t m_capacity = 0;
};

} // namespace lucent::gl
