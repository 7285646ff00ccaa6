#include "Renderer.h"

#include "passes/ConeTracePass.h"
#include "passes/ForwardPass.h"
#include "passes/GpuScene.h"
#include "passes/ShadowCubePass.h"
#include "passes/ShadowPass.h"
#include "passes/TonemapPass.h"
#include "passes/VoxelGridLayout.h"
#include "passes/VoxelizePass.h"

#include <chrono>

namespace lucent {

Renderer::Renderer(const std::filesystem::path& root)
    : m_caps(GlCapabilities::probe()), m_gpu(std::make_unique<GpuScene>()),
      m_shadow(std::make_unique<ShadowPass>(root)), m_forward(std::make_unique<ForwardPass>(root)),
      m_tonemap(std::make_unique<TonemapPass>(root)), m_overlay(std::make_unique<OverlayPass>(root)),
      m_display(std::make_unique<gl::Framebuffer>()), m_shadowCube(std::make_unique<ShadowCubePass>(root, m_caps.viewportLayerArray)), m_voxelize(std::make_unique<VoxelizePass>(root, m_caps)),
      m_coneTrace(std::make_unique<ConeTracePass>(root))
{
    m_gpu->update(RenderScene{}, RenderChangeAll);
}

Renderer::~Renderer() = default;

namespace {
// What the voxel grid holds depends on everything but the camera.
constexpr unsigned kVoxelChanges =
    RenderChangeGeometry | RenderChangeInstances | RenderChangeMaterials | RenderChangeTextures | RenderChangeLights;
} // namespace

/// The stand-in sun is left out where the scene emits light (RenderScene::useStandInSun), as
/// the path tracer leaves it out, so that every method renders the same lighting.
static void dropStandInSun(RenderScene& s)
{
    if (s.defaultLight && !s.useStandInSun())
        s.lights.clear();
}

void Renderer::updateScene(RenderScene scene, unsigned changes)
{
    dropStandInSun(scene);
    m_gpu->update(std::move(scene), changes);
    if (changes & kVoxelChanges)
        m_voxelsDirty = true;
}

void Renderer::editScene(const std::function<void(RenderScene&)>& edit, unsigned changes)
{
    m_gpu->edit(
        [&](RenderScene& s) {
            edit(s);
            dropStandInSun(s);
        },
        changes);
    if (changes & kVoxelChanges)
        m_voxelsDirty = true;
}

const VoxelGridLayout& Renderer::voxelLayout() const { return m_voxelize->layout(); }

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

    const ShadowPass* shadow = shadowLight >= 0 ? m_shadow.get() : nullptr;
    // Point and spot lights: a cube each (the first few), every frame as the sun's map is.
    const ShadowCubePass* cubes = nullptr;
    if (m_settings.shadows) {
        m_stats.drawCalls += m_shadowCube->render(*m_gpu, std::max(m_settings.shadowMapSize / 4, 128));
        if (m_shadowCube->lightCount() > 0)
            cubes = m_shadowCube.get();
    }
    m_forward->setPointShadows(cubes);
    m_voxelize->setPointShadows(cubes);
    m_forward->resize(width, height, m_settings.vxgi);
    glm::mat4 proj = camera.projection(float(width) / float(height));
    m_viewProj = proj * camera.view;
    m_stats.drawCalls += m_forward->renderOpaque(*m_gpu, camera.view, proj, camera.position(), shadow, shadowLight,
                                                 &m_stats.triangles);
    if (m_settings.vxgi) {
        glm::vec3 lo, hi;
        s.worldBounds(lo, hi);
        const VoxelGridLayout layout = VoxelGridLayout::compute(m_settings.voxels, lo, hi, camera.position());
        if (m_voxelsDirty || layout != m_voxelize->layout() || shadowLight != m_voxelShadowLight) {
            m_voxelize->setSky(m_hasConeSky ? m_coneSky : s.skyAmbient);
            m_stats.drawCalls += m_voxelize->voxelize(*m_gpu, layout, shadow, shadowLight);
            m_voxelsDirty = false;
            m_voxelShadowLight = shadowLight;
            ++m_stats.voxelizations;
        }
        m_coneTrace->render(*m_forward, *m_voxelize, m_viewProj, camera.position(), m_hasConeSky ? m_coneSky : s.skyAmbient,
                            m_settings.coneTraceScale);
    }
    m_stats.drawCalls += m_forward->renderBlended(*m_gpu, camera.position(), &m_stats.triangles);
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

std::vector<float> Renderer::readIndirect() const
{
    std::vector<float> px(std::size_t(m_width) * m_height * 4, 0.0f);
    const gl::Texture& t = m_coneTrace->indirect();
    if (m_settings.vxgi && t.id() != 0 && t.width() == m_width && t.height() == m_height) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    }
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
