#pragma once
#include "gl/Program.h"
#include "RenderSettings.h"
#include "gl/Texture.h"

#include <filesystem>

namespace lucent {

/// Exposure + ACES and sRGB, or AgX (RenderSettings::tonemapper), from the HDR target into a display framebuffer, with BloomPass's result
/// added first when one is given.
class TonemapPass
{
public:
    explicit TonemapPass(const std::filesystem::path& shaderRoot);
    void render(const gl::Texture& hdr, GLuint targetFbo, int x, int y, int width, int height, float exposure,
                const gl::Texture* bloom = nullptr, float bloomStrength = 0.0f, Tonemapper tonemapper = Tonemapper::Aces);

private:
    gl::Program m_program;
    gl::GlHandle<gl::deleteVertexArray> m_emptyVao;
};

} // namespace lucent
