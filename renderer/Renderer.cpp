#include "Renderer.h"

#include "bvh/SceneBvh.h"
#include "passes/ConeTracePass.h"
#include "passes/CullPass.h"
#include "passes/HiZPass.h"
#include "passes/DeferredLightingPass.h"
#include "passes/ForwardPass.h"
#include "passes/GbufferPass.h"
#include "passes/GpuScene.h"
#include "passes/ShadowCubePass.h"
#include "passes/ShadowPass.h"
#include "passes/BloomPass.h"
#include "passes/SsaoPass.h"
#include "passes/TaaPass.h"
#include "passes/SsrPass.h"
#include "passes/AtmospherePass.h"
#include "passes/VolumetricPass.h"
#include "passes/OitPass.h"
#include "passes/TonemapPass.h"
#include "passes/VoxelGridLayout.h"
#include "passes/VoxelizePass.h"
#include "pathtrace/GpuSceneBvh.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace lucent {

Renderer::Renderer(const std::filesystem::path& root)
    : m_caps(GlCapabilities::probe()), m_gpu(std::make_unique<GpuScene>()),
      m_shadow(std::make_unique<ShadowPass>(root)), m_cull(std::make_unique<CullPass>(root, m_caps.indirectParameters)), m_hiz(std::make_unique<HiZPass>(root)), m_gbuffer(std::make_unique<GbufferPass>(root)),
      m_lighting(std::make_unique<DeferredLightingPass>(root)), m_forward(std::make_unique<ForwardPass>(root)),
      m_tonemap(std::make_unique<TonemapPass>(root)), m_bloom(std::make_unique<BloomPass>(root)), m_ssao(std::make_unique<SsaoPass>(root)), m_taa(std::make_unique<TaaPass>(root)), m_ssr(std::make_unique<SsrPass>(root)), m_atmosphere(std::make_unique<AtmospherePass>(root)), m_volumetric(std::make_unique<VolumetricPass>(root)), m_oit(std::make_unique<OitPass>(root)), m_upsampled(std::make_unique<gl::Framebuffer>()), m_overlay(std::make_unique<OverlayPass>(root)),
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
// What the shadow maps see: the casters (alpha masks included) and the lights.
constexpr unsigned kShadowChanges = kVoxelChanges;

/// The scene without the instances whose mesh has no opaque primitive (all blended or masked):
/// shadow rays treat every triangle they meet as opaque, so those would cast solid shadows.
RenderScene shadowCasters(const RenderScene& s)
{
    RenderScene casters = s;
    std::erase_if(casters.instances, [&](const RenderInstance& inst) {
        const RenderMesh& mesh = s.meshes[inst.mesh];
        for (std::uint32_t p = mesh.firstPrimitive; p < mesh.firstPrimitive + mesh.primitiveCount; ++p) {
            const int m = s.primitives[p].material;
            if (m < 0 || m >= int(s.materials.size()) || s.materials[m].alphaMode == ALPHA_OPAQUE)
                return false;
        }
        return true;
    });
    return casters;
}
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
    noteChanges(changes);
}

void Renderer::restartAccumulation()
{
    m_coneTrace->restartSequence();
    m_taa->restart();
    m_stillTaaFrames = 0;
    m_taaLastFrame = false;
    m_vxgiLastFrame = false;
    m_stillConeFrames = 0;
}

bool Renderer::needsMoreFrames() const
{
    const bool cones = m_settings.vxgi && m_settings.coneTemporalFrames > 1 && m_stillConeFrames < m_settings.coneTemporalFrames;
    // TAA: a still view converges once every offset of the jitter cycle has been drawn.
    return cones || (m_settings.taa && m_stillTaaFrames < m_taa->sequenceLength());
}

void Renderer::noteChanges(unsigned changes)
{
    if (changes & RenderChangeInstances)
        m_sceneEdited = true; // instances move: their pixels' history is reprojected, not still
    if (changes)
        m_sceneChanged = true; // any change: TAA's history is not exact (a new colour, a moved light)
    if (changes & kVoxelChanges)
        m_voxelsDirty = true;
    if (changes & kShadowChanges)
        m_shadowsDirty = true;
    m_shadowBvhChanges |= changes;
}

void Renderer::editScene(const std::function<void(RenderScene&)>& edit, unsigned changes)
{
    m_gpu->edit(
        [&](RenderScene& s) {
            edit(s);
            dropStandInSun(s);
        },
        changes);
    noteChanges(changes);
}

const gl::Texture& Renderer::finalHdr() const
{
    return m_finalHdr ? *m_finalHdr : m_gbuffer->target().color(GbufferPass::Color);
}

const VoxelGridLayout& Renderer::voxelLayout() const { return m_voxelize->layout(); }

const RenderScene& Renderer::scene() const { return m_gpu->scene(); }

void Renderer::updateShadowBvh()
{
    constexpr unsigned kBvhChanges = RenderChangeGeometry | RenderChangeInstances | RenderChangeMaterials;
    if (m_gpuShadowBvh && !(m_shadowBvhChanges & kBvhChanges))
        return;
    const RenderScene casters = shadowCasters(m_gpu->scene());
    if (!m_shadowBvh) {
        m_shadowBvh = std::make_unique<SceneBvh>();
        m_shadowBvh->build(casters);
    } else {
        // Materials decide which instances cast; a change of them can change the instance list.
        m_shadowBvh->update(casters, (m_shadowBvhChanges & RenderChangeMaterials) ? RenderChangeAll : m_shadowBvhChanges);
    }
    m_gpuShadowBvh = std::make_unique<GpuSceneBvh>(casters, *m_shadowBvh);
    m_shadowBvhChanges = 0;
}

void Renderer::render(const RenderCamera& camera, int width, int height)
{
    auto t0 = std::chrono::steady_clock::now();
    m_timer->beginFrame(); // present() adds its passes to this frame
    width = std::max(width, 1);
    height = std::max(height, 1);
    m_width = width;
    m_height = height;
    m_stats = {};
    const RenderScene& s = m_gpu->scene();
    const bool rayTraced = m_settings.shadows && m_settings.rayTracedShadows;

    int shadowLight = -1;
    if (m_settings.shadows)
        for (std::size_t i = 0; i < s.lights.size(); ++i)
            if (int(s.lights[i].positionType.w) == LIGHT_DIRECTIONAL && s.lights[i].cone.z > 0.0f) {
                shadowLight = int(i);
                break;
            }
    // The maps depend on the casters and lights, not on the camera: drawn again only when those
    // (or the map size) changed. VXGI's voxelization reads them too, even with ray-traced shadows.
    const bool needMaps = m_settings.shadows && (!rayTraced || m_settings.vxgi);
    const bool redrawMaps = needMaps && (m_shadowsDirty || shadowLight != m_shadowMapLight ||
                                         m_settings.shadowMapSize != m_shadowMapSize);
    if (redrawMaps) {
        m_timer->begin("shadows");
        if (shadowLight >= 0) {
            m_stats.drawCalls += m_shadow->render(*m_gpu, shadowLight, m_settings.shadowMapSize);
            ++m_stats.shadowMapRenders;
        }
        m_stats.drawCalls += m_shadowCube->render(*m_gpu, std::max(m_settings.shadowMapSize / 4, 128));
        m_stats.shadowMapRenders += m_shadowCube->lightCount();
        m_timer->end();
        m_shadowsDirty = false;
        m_shadowMapLight = shadowLight;
        m_shadowMapSize = m_settings.shadowMapSize;
    }
    // Maps nothing reads are given back (drawn again when needed: the light or shadows return).
    if (!needMaps && (m_shadow->gpuBytes() || m_shadowCube->gpuBytes())) {
        m_shadow->release();
        m_shadowCube->release();
        m_shadowsDirty = true;
    } else if (shadowLight < 0 && m_shadow->gpuBytes()) {
        m_shadow->release();
    }
    const ShadowPass* shadow = needMaps && shadowLight >= 0 ? m_shadow.get() : nullptr;
    const ShadowCubePass* cubes = needMaps && m_shadowCube->lightCount() > 0 ? m_shadowCube.get() : nullptr;
    m_voxelize->setPointShadows(cubes);

    glm::mat4 proj = camera.projection(float(width) / float(height));
    m_viewProj = proj * camera.view;
    // TAA moves the projection by a sub-pixel offset each frame. m_viewProj stays unjittered
    // (velocity, overlays, picking, the still-view tests); what is drawn uses drawViewProj.
    // A render scale below 1 draws fewer pixels than the output: TAA then upscales them
    // temporally; without TAA the image is stretched bilinearly.
    const float scale = std::clamp(m_settings.renderScale, RenderSettings::kMinRenderScale, 1.0f);
    const int renderWidth = scale < 1.0f ? std::max(1, int(std::lround(float(width) * scale))) : width;
    const int renderHeight = scale < 1.0f ? std::max(1, int(std::lround(float(height) * scale))) : height;
    m_taa->setScale(scale);
    const glm::vec2 jitter = m_settings.taa ? m_taa->jitterNdc(renderWidth, renderHeight) : glm::vec2(0.0f);
    const float lodBias = m_settings.taa && scale < 1.0f ? std::log2(scale) : 0.0f;
    const glm::mat4 drawViewProj = glm::translate(glm::mat4(1.0f), glm::vec3(jitter, 0.0f)) * m_viewProj;
    if (!m_hasPrevViewProj)
        m_prevViewProj = m_viewProj;
    m_gbuffer->resize(renderWidth, renderHeight);
    // One cull of the camera's frustum serves the opaque and the blended draws.
    DrawFilter cameraDraws;
    cameraDraws.multiDraw = m_settings.multiDrawIndirect;
    const bool occlusion = m_settings.frustumCulling && m_settings.occlusionCulling;
    if (m_settings.frustumCulling) {
        m_timer->begin("cull");
        if (occlusion)
            m_cull->cullFirstPhase(*m_gpu, m_viewProj);
        else
            m_cull->cull(*m_gpu, m_viewProj);
        m_timer->end();
        cameraDraws.cull = m_cull.get();
    }
    m_timer->begin("gbuffer");
    m_gbuffer->begin(*m_gpu, s.skyAmbient);
    m_stats.drawCalls += m_gbuffer->draw(*m_gpu, drawViewProj, m_prevViewProj, cameraDraws, &m_stats.triangles, jitter, lodBias);
    m_timer->end();
    if (occlusion) {
        // What the first phase drew (last frame's visible surfaces) hides the rest or not; the
        // second phase draws what it does not hide and the first phase left out.
        m_timer->begin("occlusion");
        m_hiz->build(m_gbuffer->target().depth());
        m_cull->cullSecondPhase(*m_gpu, m_viewProj, *m_hiz);
        m_timer->end();
        m_timer->begin("gbuffer (uncovered)");
        DrawFilter uncovered = cameraDraws;
        uncovered.secondPhase = true;
        m_stats.drawCalls += m_gbuffer->draw(*m_gpu, drawViewProj, m_prevViewProj, uncovered, &m_stats.triangles, jitter, lodBias);
        m_timer->end();
    } else if (m_hiz->gpuBytes()) {
        m_hiz->release();
    }
    m_gbuffer->finish(*m_gpu);
    // SSAO scales the G-buffer's occlusion, which the ambient term below and VXGI's indirect
    // light read; off, its image is given back.
    if (m_settings.ssao) {
        m_timer->begin("ssao");
        m_ssao->render(*m_gbuffer, drawViewProj, camera.position(), m_settings.ssaoRadius, m_settings.ssaoIntensity);
        m_timer->end();
    } else if (m_ssao->gpuBytes())
        m_ssao->release();

    LightingInputs lighting;
    lighting.viewProj = drawViewProj;
    lighting.textureLodBias = lodBias;
    lighting.cameraPos = camera.position();
    lighting.shadow = rayTraced ? nullptr : shadow;
    lighting.shadowLight = rayTraced ? -1 : shadowLight;
    lighting.pointShadows = rayTraced ? nullptr : cubes;
    lighting.ambient = !m_settings.vxgi;
    // With the atmosphere, its sky lights the ambient term, VXGI's escaping cones and the
    // reflections' fallback, as it is the path tracer's environment.
    if (m_settings.atmosphere)
        lighting.skyAmbient = m_atmosphere->ambientSky(s);
    const glm::vec3 skyAmbient = lighting.skyAmbient.value_or(s.skyAmbient);
    const glm::vec3 coneSky = m_hasConeSky ? m_coneSky : skyAmbient;
    if (!rayTraced && m_gpuShadowBvh) {
        // Shadow maps again: the BVH is built afresh if ray-traced shadows come back.
        m_shadowBvh.reset();
        m_gpuShadowBvh.reset();
        m_shadowBvhChanges = ~0u;
    }
    if (rayTraced) {
        updateShadowBvh();
        lighting.shadowBvh = m_gpuShadowBvh.get();
        glm::vec3 center;
        s.boundingSphere(center, lighting.sceneRadius);
        lighting.sceneRadius = std::max(lighting.sceneRadius + glm::length(center - camera.position()), 1e-3f);
    }
    if (m_settings.atmosphere) {
        m_timer->begin("atmosphere");
        m_atmosphere->render(*m_gbuffer, s, drawViewProj, camera.position());
        m_timer->end();
    } else if (m_atmosphere->gpuBytes()) {
        m_atmosphere->release();
    }
    m_timer->begin("lighting");
    m_lighting->render(*m_gbuffer, *m_gpu, lighting);
    m_timer->end();

    if (m_settings.vxgi) {
        glm::vec3 lo, hi;
        s.worldBounds(lo, hi);
        const VoxelGridLayout layout = VoxelGridLayout::compute(m_settings.voxels, lo, hi, camera.position());
        // The sky lights the voxels too: the atmosphere switched or its sun moved re-voxelizes.
        if (m_voxelsDirty || layout != m_voxelize->layout() || shadowLight != m_voxelShadowLight || coneSky != m_voxelSky) {
            m_voxelize->setSky(coneSky);
            m_voxelSky = coneSky;
            m_timer->begin("voxelize");
            m_stats.drawCalls += m_voxelize->voxelize(*m_gpu, layout, shadow, shadowLight);
            m_timer->end();
            m_voxelsDirty = false;
            m_voxelShadowLight = shadowLight;
            ++m_stats.voxelizations;
        }
        m_coneTrace->setTemporalFrames(std::clamp(m_settings.coneTemporalFrames, 1, RenderSettings::kMaxConeFrames));
        // A still view (same camera, same voxels) adds one more frame to every pixel's history.
        // The history is of the last VXGI frame, which need not be the last frame.
        if (!m_vxgiLastFrame)
            m_coneTrace->resetHistory();
        const bool still = m_vxgiLastFrame && m_viewProj == m_prevViewProj && m_stats.voxelizations == 0 && !m_sceneEdited;
        m_stillConeFrames = still ? m_stillConeFrames + 1 : 1;
        m_timer->begin("conetrace");
        m_coneTrace->render(*m_gbuffer, *m_voxelize, drawViewProj, camera.position(), coneSky,
                            m_settings.coneTraceScale);
        m_timer->end();
    } else if (m_voxelize->gpuBytes() || m_coneTrace->gpuBytes()) {
        // VXGI off: its grid and targets are given back, and voxelized afresh when it returns.
        m_voxelize->release();
        m_coneTrace->release();
        m_voxelsDirty = true;
    }
    // SSR replaces the specular ambient (the sky's or VXGI's) where its rays find the screen.
    if (m_settings.ssr) {
        m_timer->begin("ssr");
        m_ssr->render(*m_gbuffer, drawViewProj, camera.position(), m_settings.ssrMaxDistance, m_settings.ssrMaxRoughness,
                      m_settings.vxgi ? &m_coneTrace->specularLight() : nullptr, skyAmbient, s.groundAmbient,
                      m_settings.ssrHierarchical);
        m_timer->end();
    } else if (m_ssr->gpuBytes()) {
        m_ssr->release();
    }
    // The blended surfaces: sorted per object and blended (ForwardPass), or with OIT drawn in any
    // order into per-pixel layers, sorted per pixel and composited by the resolve (OitPass).
    m_timer->begin("forward");
    if (m_settings.oit)
        m_stats.drawCalls += m_oit->gather(*m_gpu, *m_gbuffer, lighting, cameraDraws, &m_stats.triangles);
    else
        m_stats.drawCalls += m_forward->renderBlended(*m_gpu, *m_gbuffer, lighting, cameraDraws, &m_stats.triangles);
    m_timer->end();
    if (m_settings.oit && m_oit->gathered()) {
        m_timer->begin("oit resolve");
        m_oit->resolve(*m_gbuffer);
        m_timer->end();
    } else if (!m_settings.oit && m_oit->gpuBytes()) {
        m_oit->release(); // off: the layers are given back
    }
    // The fog lies over everything drawn, blended surfaces included, before TAA averages its noise.
    if (m_settings.volumetric) {
        m_timer->begin("volumetric");
        glm::vec3 centre;
        float radius = 0.0f;
        s.boundingSphere(centre, radius);
        const float reach = std::max(radius + glm::length(centre - camera.position()), 1.0f);
        m_volumetric->render(*m_gbuffer, *m_gpu, drawViewProj, camera.position(), shadow, shadowLight,
                             cubes, m_settings.fogDensity, m_settings.fogAnisotropy, reach);
        m_timer->end();
    }
    // TAA resolves the whole lit image, blended surfaces included, before bloom reads it.
    if (m_settings.taa) {
        // A history of another size is none (TaaPass starts over); its size is the last output's.
        const bool sameSize = m_taa->output().width() == width && m_taa->output().height() == height;
        const bool still = m_taaLastFrame && m_viewProj == m_prevViewProj && !m_sceneEdited && sameSize;
        // Exact history (averaged as it is, unclipped): nothing at all changed since the last
        // frame, neither the scene nor the settings that shape the lit image.
        const bool exact = still && !m_sceneChanged && m_settings == m_lastTaaSettings;
        m_lastTaaSettings = m_settings;
        m_stillTaaFrames = still ? m_stillTaaFrames + 1 : 1;
        m_timer->begin("taa");
        m_taa->resolve(*m_gbuffer, m_viewProj, m_prevViewProj, width, height, exact);
        m_timer->end();
    } else if (m_taa->gpuBytes()) {
        m_taa->release(); // off: the history is given back
    }
    const bool stretched = !m_settings.taa && (renderWidth != width || renderHeight != height);
    if (stretched) {
        m_timer->begin("upscale");
        if (m_upsampled->width() != width || m_upsampled->height() != height)
            m_upsampled->create(width, height, {GL_RGBA16F}, 0);
        const gl::Framebuffer& g = m_gbuffer->target();
        glNamedFramebufferReadBuffer(g.id(), GL_COLOR_ATTACHMENT0 + GbufferPass::Color);
        glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        glBlitNamedFramebuffer(g.id(), m_upsampled->id(), 0, 0, renderWidth, renderHeight, 0, 0, width, height,
                               GL_COLOR_BUFFER_BIT, GL_LINEAR);
        m_timer->end();
    } else if (m_upsampled->bytes()) {
        *m_upsampled = gl::Framebuffer();
    }
    m_finalHdr = m_settings.taa ? &m_taa->output() : stretched ? &m_upsampled->color(0) : &m_gbuffer->target().color(GbufferPass::Color);
    if (m_settings.bloom) {
        m_timer->begin("bloom");
        m_bloom->render(*m_finalHdr, m_settings.bloomThreshold);
        m_timer->end();
    } else if (m_bloom->gpuBytes())
        m_bloom->release(); // off: the chain is given back
    m_prevViewProj = m_viewProj;
    m_hasPrevViewProj = true;
    m_sceneEdited = false;
    m_sceneChanged = false;
    m_vxgiLastFrame = m_settings.vxgi;
    m_taaLastFrame = m_settings.taa;
    m_stats.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void Renderer::present(GLuint targetFbo, int width, int height, std::uint64_t selectedNode,
                       const std::vector<OverlayVertex>& lines)
{
    m_timer->begin("tonemap");
    tonemap(targetFbo, width, height);
    m_timer->end();
    m_timer->begin("overlay");
    if (m_settings.highlightSelection && selectedNode)
        m_overlay->drawSelection(*m_gpu, selectedNode, m_viewProj, glm::vec4(1.0f, 0.55f, 0.1f, 0.35f));
    m_overlay->drawLines(lines, m_viewProj);
    m_timer->end();
}

void Renderer::tonemap(GLuint targetFbo, int width, int height)
{
    // The chain sums its levels: divided by their count, the strength is that of one blur.
    const bool bloom = m_settings.bloom && m_bloom->levelCount() > 0;
    m_tonemap->render(finalHdr(), targetFbo, 0, 0, width, height, m_settings.exposure,
                      bloom ? &m_bloom->result() : nullptr,
                      bloom ? m_settings.bloomStrength / float(m_bloom->levelCount()) : 0.0f, m_settings.tonemapper);
}

MemoryReport Renderer::memoryReport() const
{
    MemoryReport r;
    m_gpu->reportMemory(r);
    r.addGpu(MemorySubsystem::Geometry, m_cull->gpuBytes() + m_gbuffer->bufferBytes());
    r.addCpu(MemorySubsystem::Geometry, m_gbuffer->cpuBytes());
    if (m_shadowBvh)
        r.addCpu(MemorySubsystem::Bvh, m_shadowBvh->bytes());
    if (m_gpuShadowBvh) {
        r.addGpu(MemorySubsystem::Bvh, m_gpuShadowBvh->gpuBytes());
        r.addCpu(MemorySubsystem::Bvh, m_gpuShadowBvh->cpuBytes());
    }
    r.addGpu(MemorySubsystem::VoxelGrid, m_voxelize->gpuBytes());
    r.addGpu(MemorySubsystem::RenderTargets, m_gbuffer->bytes() + m_coneTrace->gpuBytes() + m_display->bytes() +
                                                     m_bloom->gpuBytes() + m_ssao->gpuBytes() + m_taa->gpuBytes() +
                                                     m_upsampled->bytes() + m_ssr->gpuBytes() +
                                                     m_atmosphere->gpuBytes() + m_oit->gpuBytes() + m_hiz->gpuBytes());
    r.addGpu(MemorySubsystem::Shadows, m_shadow->gpuBytes() + m_shadowCube->gpuBytes());
    r.addGpu(MemorySubsystem::Other, m_overlay->gpuBytes());
    return r;
}

std::vector<float> Renderer::readLinear() const
{
    std::vector<float> px(std::size_t(m_width) * m_height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(finalHdr().id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    return px;
}

std::vector<float> Renderer::readIndirect() const
{
    std::vector<float> px(std::size_t(m_width) * m_height * 4, 0.0f);
    const gl::Texture& t = m_coneTrace->indirect();
    if (!m_settings.vxgi || t.id() == 0)
        return px;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (t.width() == m_width && t.height() == m_height) {
        glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
        return px;
    }
    // Below render scale 1 the cones ran at the rendered size: stretched bilinearly to the
    // output's, as the image without TAA is.
    GLuint source = 0;
    glCreateFramebuffers(1, &source);
    const gl::GlHandle<gl::deleteFramebuffer> sourceHandle(source);
    glNamedFramebufferTexture(source, GL_COLOR_ATTACHMENT0, t.id(), 0);
    glNamedFramebufferReadBuffer(source, GL_COLOR_ATTACHMENT0);
    gl::Framebuffer stretched;
    stretched.create(m_width, m_height, {GL_RGBA32F}, 0);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glBlitNamedFramebuffer(source, stretched.id(), 0, 0, t.width(), t.height(), 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT,
                           GL_LINEAR);
    glGetTextureImage(stretched.color(0).id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
    return px;
}

std::vector<std::uint8_t> Renderer::readDisplay()
{
    if (m_display->width() != m_width || m_display->height() != m_height)
        m_display->create(m_width, m_height, {GL_RGBA8}, 0);
    tonemap(m_display->id(), m_width, m_height);
    std::vector<std::uint8_t> px(std::size_t(m_width) * m_height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(m_display->color(0).id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
    return px;
}

} // namespace lucent
