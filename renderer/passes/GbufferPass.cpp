#include "GbufferPass.h"

namespace lucent {

GbufferPass::GbufferPass(const std::filesystem::path& root)
    : m_program(gl::Program::graphics(root, "mesh.vert", "gbuffer.frag", "#define GBUFFER 1"))
{
}

void GbufferPass::resize(int width, int height)
{
    if (m_fb.width() == width && m_fb.height() == height && m_fb.id() != 0)
        return;
    // Half floats throughout: an 8-bit linear albedo or f0 bands in the darks (f0 = 0.04 would
    // be off by 10%).
    m_fb.create(width, height, std::vector<GLenum>(AttachmentCount, GL_RGBA16F), GL_DEPTH_COMPONENT32F);
}

std::size_t GbufferPass::bytes() const
{
    return m_fb.bytes();
}

void GbufferPass::begin(const GpuScene& gpu, const glm::vec3& sky)
{
    const float clear[4] = {sky.r, sky.g, sky.b, 1.0f}; // the sky behind everything
    glClearNamedFramebufferfv(m_fb.id(), GL_COLOR, Color, clear);
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int i = NormalRoughness; i < AttachmentCount; ++i)
        glClearNamedFramebufferfv(m_fb.id(), GL_COLOR, i, zero);
    const float one = 1.0f;
    glClearNamedFramebufferfv(m_fb.id(), GL_DEPTH, 0, &one);
    // Velocity from the instances' own motion: last frame's matrices while the instance list
    // keeps its shape (an animation moves instances, it does not reorder them).
    m_previousKnown = m_previousWorld.size() == gpu.scene().instances.size();
    if (m_previousKnown && !m_previousWorld.empty()) {
        m_previousWorldBuffer.upload(m_previousWorld);
        m_previousWorldTexture.attach(m_previousWorldBuffer);
    }
}

int GbufferPass::draw(const GpuScene& gpu, const glm::mat4& viewProj, const glm::mat4& prevViewProj,
                      const DrawFilter& filter, long long* triangles, glm::vec2 jitter, float textureLodBias)
{
    m_fb.bind();
    // The colour target is the lighting pass's to write: the G-buffer pass leaves it out.
    GLenum buffers[AttachmentCount] = {GL_NONE};
    for (int i = NormalRoughness; i < AttachmentCount; ++i)
        buffers[i] = GLenum(GL_COLOR_ATTACHMENT0 + i);
    glNamedFramebufferDrawBuffers(m_fb.id(), AttachmentCount, buffers);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);

    m_program.use();
    m_program.set("uViewProj", viewProj);
    m_program.set("uPrevViewProj", prevViewProj);
    m_program.set("uJitter", jitter);
    m_program.set("uTextureLodBias", textureLodBias);
    m_program.set("uHasPrevModel", 0);
    const bool previous = m_previousKnown && !m_previousWorld.empty();
    if (previous)
        m_previousWorldTexture.bind(13); // mesh.vert's uDrawPreviousWorlds
    DrawFilter opaque = filter;
    opaque.blended = false;
    opaque.opaque = true;
    opaque.previousWorld = previous ? &m_previousWorld : nullptr;
    const int calls = drawScene(gpu, m_program, opaque, triangles);
    const GLenum colourOnly[1] = {GL_COLOR_ATTACHMENT0};
    glNamedFramebufferDrawBuffers(m_fb.id(), 1, colourOnly);
    return calls;
}

void GbufferPass::finish(const GpuScene& gpu)
{
    m_previousWorld.clear();
    for (const RenderInstance& inst : gpu.scene().instances)
        m_previousWorld.push_back(inst.world);
}

} // namespace lucent
