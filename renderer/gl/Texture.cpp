#include "Texture.h"

#include <algorithm>
#include <bit>

namespace lucent::gl {

void Texture::create2D(GLenum internalFormat, int width, int height, int levels)
{
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (levels <= 0)
        levels = int(std::bit_width(unsigned(std::max(width, height))));
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, levels, internalFormat, width, height);
    m_handle = GlHandle<deleteTexture>(id);
    m_width = width;
    m_height = height;
    m_depth = 1;
    m_levels = levels;
    m_format = internalFormat;
    setFilter(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}

void Texture::createCubeArray(GLenum internalFormat, int size, int cubes)
{
    size = std::max(size, 1);
    cubes = std::max(cubes, 1);
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP_ARRAY, 1, &id);
    glTextureStorage3D(id, 1, internalFormat, size, size, 6 * cubes);
    m_handle = GlHandle<deleteTexture>(id);
    m_width = m_height = size;
    m_depth = 6 * cubes;
    m_levels = 1;
    m_format = internalFormat;
    setFilter(GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}

void Texture::create3D(GLenum internalFormat, int width, int height, int depth, int levels)
{
    width = std::max(width, 1);
    height = std::max(height, 1);
    depth = std::max(depth, 1);
    if (levels <= 0)
        levels = int(std::bit_width(unsigned(std::max({width, height, depth}))));
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_3D, 1, &id);
    glTextureStorage3D(id, levels, internalFormat, width, height, depth);
    m_handle = GlHandle<deleteTexture>(id);
    m_width = width;
    m_height = height;
    m_depth = depth;
    m_levels = levels;
    m_format = internalFormat;
    setFilter(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

void Texture::upload(int level, GLenum format, GLenum type, const void* pixels)
{
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(m_handle.id(), level, 0, 0, std::max(m_width >> level, 1),
                        std::max(m_height >> level, 1), format, type, pixels);
}

void Texture::generateMipmaps() { glGenerateTextureMipmap(m_handle.id()); }

void Texture::setFilter(GLenum minFilter, GLenum magFilter)
{
    glTextureParameteri(m_handle.id(), GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glTextureParameteri(m_handle.id(), GL_TEXTURE_MAG_FILTER, GLint(magFilter));
}

void Texture::setWrap(GLenum s, GLenum t)
{
    glTextureParameteri(m_handle.id(), GL_TEXTURE_WRAP_S, GLint(s));
    glTextureParameteri(m_handle.id(), GL_TEXTURE_WRAP_T, GLint(t));
}

} // namespace lucent::gl
