#pragma once
#include "GlHandle.h"

#include <cstddef>

namespace lucent::gl {

/// Immutable-storage 2D texture (DSA).
class Texture
{
public:
    /// levels 0 = a full mip chain.
    void create2D(GLenum internalFormat, int width, int height, int levels = 1);
    /// `cubes` cube maps of size x size in one cube-map array (6 layers each), one level.
    void createCubeArray(GLenum internalFormat, int size, int cubes);
    /// A 3D texture (the voxel grids); levels 0 = a full mip chain.
    void create3D(GLenum internalFormat, int width, int height, int depth, int levels = 1);
    void upload(int level, GLenum format, GLenum type, const void* pixels);
    void generateMipmaps();
    void setFilter(GLenum minFilter, GLenum magFilter);
    void setWrap(GLenum s, GLenum t);

    GLuint id() const { return m_handle.id(); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    int depth() const { return m_depth; } ///< 1 for 2D textures
    int levels() const { return m_levels; }
    GLenum format() const { return m_format; }
    void bind(GLuint unit) const { glBindTextureUnit(unit, m_handle.id()); }
    /// Bytes of the storage this texture allocated (every level); 0 when it has none.
    std::size_t bytes() const { return m_handle ? m_bytes : 0; }

    /// Bytes of immutable storage for `levels` levels (0: a full chain) of a texture of
    /// `target` (GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP_ARRAY: depth = layers, which
    /// do not shrink down the chain). What create*() records; callers size an allocation
    /// before making it with the same arithmetic. Throws std::logic_error for a format it
    /// does not know, so a new format cannot go uncounted.
    static std::size_t storageBytes(GLenum target, GLenum internalFormat, int width, int height, int depth, int levels);
    /// Bytes per texel of an uncompressed sized internal format (what storageBytes() uses).
    static std::size_t texelBytes(GLenum internalFormat);

private:
    GlHandle<deleteTexture> m_handle;
    int m_width = 0, m_height = 0, m_depth = 1, m_levels = 1;
    GLenum m_format = 0;
    std::size_t m_bytes = 0;
};

} // namespace lucent::gl
