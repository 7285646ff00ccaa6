#pragma once
#include "gl/Program.h"
#include "gl/Texture.h"

#include <filesystem>

namespace lucent {

/// Exposure + ACES + sRGB from the HDR target into a display framebuffer.
class TonemapPass
{
public:
    explicit TonemapPass(const std::filesystem::path& shaderRoot);
    void render(const gl::Texture& hdr, GLuint targetFbo, int x, int y, int width, int height, float exposure);

private:
    gl::Program m_program;
    gl::GlHandle<gl::deleteVertexArray> m_emptyVao;
};

} // namespace lucent
