#include "TonemapPass.h"

namespace lucent {

TonemapPass::TonemapPass(const std::filesystem::path& root)
    : m_program(gl::Program::graphics(root, "fullscreen.vert", "tonemap.frag"))
{
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    m_emptyVao = gl::GlHandle<gl::deleteVertexArray>(vao);
}

void TonemapPass::render(const gl::Texture& hdr, GLuint targetFbo, int x, int y, int width, int height,
                         float exposure, const gl::Texture* bloom, float bloomStrength, Tonemapper tonemapper)
{
    glBindFramebuffer(GL_FRAMEBUFFER, targetFbo);
    glViewport(x, y, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    m_program.use();
    m_program.set("uExposure", exposure);
    m_program.set("uTonemapper", tonemapper == Tonemapper::Agx ? 1 : 0);
    hdr.bind(0);
    m_program.set("uBloomStrength", bloom ? bloomStrength : 0.0f);
    (bloom ? *bloom : hdr).bind(1);
    glBindVertexArray(m_emptyVao.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace lucent
