#include "Renderer.h"

#include "passes/ForwardPass.h"
#include "passes/GpuScene.h"
#include "passes/ShadowPass.h"
#include "passes/TonemapPass.h"

#include <chrono>

namespace lucent {

Renderer::Renderer(const std::filesystem::path& root)
    : m_caps(GlCapabilities::probe()), m_gpu(std::make_unique<GpuScene>()),
      m_shadow(std::make_unique<ShadowPass>(root)), m_forward(std::make_unique<ForwardPass>(root)),
      m_tonemap(std::make_unique<TonemapPass>(root)), m_overlay(std::make_unique<OverlayPass>(root)),
      m_display(std::make_unique<gl::Framebuffer>())
{
    m_gpu->update(RenderScene{}, RenderChangeAll);
}

Renderer::~Renderer() = default;

void Renderer::updateScene(RenderScene scene, unsigned changes) { m_gpu->update(std::move(scene), changes); }

void Renderer::editScene(const std::function<void(RenderScene&)>& edit, unsigned changes)
{
    m_gpu->edit(edit, changes);
}

const RenderScene& Renderer::scene() const { return m_gpu->scene(); }

void Renderer::render(const RenderCamera& camera, int width, int height)
{
    auto t0 = std::chrono::steady_clock::now();
    width = std::max(width, 1);
    height = std::max(height, 1);
    m_width = width;
    m_height = height;
    m_stats = {};
    const RenderScene& s = m_gpu->scene();

    int shadowLight = -1;
    if (m_settings.shadows)
        for (std::size_t i = 0; i < s.lights.size(); ++i)
            if (int(s.lights[i].positionType.w) == LIGHT_DIRECTIONAL && s.lights[i].cone.z > 0.0f) {
                shadowLight = int(i);
                break;
            }
    if (shadowLight >= 0)
        m_stats.drawCalls += m_shadow->render(*m_gpu, shadowLight, m_settings.shadowMapSize);

    m_forward->resize(width, height);
    glm::mat4 proj = camera.projection(float(width) / float(height));
    m_viewProj = proj * camera.view;
    m_stats.drawCalls += m_forward->render(*m_gpu, camera.view, proj, camera.position(),
                                           shadowLight >= 0 ? m_shadow.get() : nullptr, shadowLight,
                                           &m_stats.triangles);
    m_stats.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Renderer::present(GLuint targetFbo, int width, int height, std::uint64_t selectedNode,
                       const std::vector<OverlayVertex>& lines)
{
    m_tonemap->render(m_forward->target().color(0), targetFbo, 0, 0, width, height, m_settings.exposure);
    if (m_settings.highlightSelection && selectedNode)
        m_overlay->drawSelection(*m_gpu, selectedNode, m_viewProj, glm::vec4(1.0f, 0.55f, 0.1f, 0.35f));
    m_overlay->drawLines(lines, m_viewProj);
}

std::vector<float> Renderer::readLinear() const
{
    std::vector<float> px(std::size_t(m_width) * m_height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(m_forward->target().color(0).id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    return px;
}

std::vector<std::uint8_t> Renderer::readDisplay()
{
    if (m_display->width() != m_width || m_display->height() != m_height)
        m_display->create(m_width, m_height, {GL_RGBA8}, 0);
    m_tonemap->render(m_forward->target().color(0), m_display->id(), 0, 0, m_width, m_height, m_settings.exposure);
    std::vector<std::uint8_t> px(std::size_t(m_width) * m_height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(m_display->color(0).id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
    return px;
}

} // namespace lucent
