#include "Texture.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

namespace lucent::gl {

std::size_t Texture::texelBytes(GLenum internalFormat)
{
    switch (internalFormat) {
    case GL_R8: return 1;
    case GL_RG8: case GL_R16F: case GL_DEPTH_COMPONENT16: return 2;
    case GL_RGBA8: case GL_SRGB8_ALPHA8: case GL_R32UI: case GL_R32F: case GL_RG16F: case GL_R11F_G11F_B10F:
    case GL_RGB10_A2: case GL_DEPTH_COMPONENT32F: case GL_DEPTH_COMPONENT24: case GL_DEPTH24_STENCIL8: return 4;
    case GL_RGBA16F: case GL_RG32F: return 8;
    case GL_RGBA32F: return 16;
    default: break;
    }
    throw std::logic_error("gl::Texture: no texel size known for internal format 0x" + std::to_string(internalFormat));
}

std::size_t Texture::storageBytes(GLenum target, GLenum internalFormat, int width, int height, int depth, int levels)
{
    width = std::max(width, 1);
    height = std::max(height, 1);
    depth = std::max(depth, 1);
    const bool volume = target == GL_TEXTURE_3D;
    if (levels <= 0)
        levels = int(std::bit_width(unsigned(std::max({width, height, volume ? depth : 1}))));
    std::size_t texels = 0;
    for (int l = 0; l < levels; ++l)
        texels += std::size_t(std::max(width >> l, 1)) * std::size_t(std::max(height >> l, 1)) *
                  std::size_t(volume ? std::max(depth >> l, 1) : depth);
    return texels * texelBytes(internalFormat);
}

void Texture::create2D(GLenum internalFormat, int width, int height, int levels)
{
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (levels <= 0)
        levels = int(std::bit_width(unsigned(std::max(width, height))));
    // Sized first: an unknown format throws before anything is allocated.
    const std::size_t bytes = storageBytes(GL_TEXTURE_2D, internalFormat, width, height, 1, levels);
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, levels, internalFormat, width, height);
    m_handle = GlHandle<deleteTexture>(id);
    m_width = width;
    m_height = height;
    m_depth = 1;
    m_levels = levels;
    m_format = internalFormat;
    m_bytes = bytes;
    setFilter(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
    setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
}

void Texture::createCubeArray(GLenum internalFormat, int size, int cubes)
{
    size = std::max(size, 1);
    cubes = std::max(cubes, 1);
    // Sized first: an unknown format throws before anything is allocated.
    const std::size_t bytes = storageBytes(GL_TEXTURE_CUBE_MAP_ARRAY, internalFormat, size, size, 6 * cubes, 1);
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_CUBE_MAP_ARRAY, 1, &id);
    glTextureStorage3D(id, 1, internalFormat, size, size, 6 * cubes);
    m_handle = GlHandle<deleteTexture>(id);
    m_width = m_height = size;
    m_depth = 6 * cubes;
    m_levels = 1;
    m_format = internalFormat;
    m_bytes = bytes;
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
    // Sized first: an unknown format throws before anything is allocated.
    const std::size_t bytes = storageBytes(GL_TEXTURE_3D, internalFormat, width, height, depth, levels);
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_3D, 1, &id);
    glTextureStorage3D(id, levels, internalFormat, width, height, depth);
    m_handle = GlHandle<deleteTexture>(id);
    m_width = width;
    m_height = height;
    m_depth = depth;
    m_levels = levels;
    m_format = internalFormat;
    m_bytes = bytes;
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
