#pragma once
// Orchestrates the raster passes for one frame: shadow maps (redrawn only when what they see
// changed), the opaque surfaces into a G-buffer, deferred lighting with shadow maps or shadow
// rays through the scene BVH, VXGI (voxelization when something it depends on changed, then
// cone tracing), blended surfaces forward, tonemap to the caller's framebuffer, overlays.
// Needs a current GL 4.5 context with glad loaded; knows nothing of Qt or the Document.

#include "GlCapabilities.h"
#include "MemoryReport.h"
#include "RenderSettings.h"
#include "gl/Framebuffer.h"
#include "gl/GpuTimer.h"
#include "passes/OverlayPass.h"
#include "scene/RenderScene.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

namespace lucent {

class GpuScene;
class ShadowPass;
class ShadowCubePass;
class ForwardPass;
class GbufferPass;
class CullPass;
class HiZPass;
class DeferredLightingPass;
class SceneBvh;
class GpuSceneBvh;
class TonemapPass;
class BloomPass;
class SsaoPass;
class TaaPass;
class SsrPass;
class AtmospherePass;
class VolumetricPass;
class OitPass;
class VoxelizePass;
class ConeTracePass;
struct VoxelGridLayout;

class Renderer
{
public:
    /// Compiles every program; throws gl::ShaderError with file:line messages on failure.
    explicit Renderer(const std::filesystem::path& shaderRoot);
    ~Renderer();

    /// Takes the scene by value: pass a temporary (or std::move) and nothing is copied.
    void updateScene(RenderScene scene, unsigned changes);
    /// Calls `edit(RenderScene&)` on the renderer's copy, then uploads what `changes` names:
    /// an edit that touches only instances or materials copies no geometry.
    void editScene(const std::function<void(RenderScene&)>& edit, unsigned changes);
    const RenderScene& scene() const;
    RenderSettings& settings() { return m_settings; }
    const RenderSettings& settings() const { return m_settings; }
    const GlCapabilities& capabilities() const { return m_caps; }

    /// Renders the scene into the internal HDR target at width x height.
    void render(const RenderCamera& camera, int width, int height);
    /// Tonemaps the last frame into `targetFbo` (0 = default framebuffer) and draws overlays.
    void present(GLuint targetFbo, int width, int height, std::uint64_t selectedNode = 0,
                 const std::vector<OverlayVertex>& lines = {});

    /// The last frame's linear image at the output's size: the G-buffer's colour target, or
    /// at a render scale below 1 the upscaled (TAA) or stretched image.
    const gl::Texture& finalHdr() const;
    /// Linear scene radiance of the last frame, RGBA float, rows bottom-up.
    std::vector<float> readLinear() const;
    /// Tonemapped sRGB RGBA8 of the last frame, rows bottom-up.
    std::vector<std::uint8_t> readDisplay();

    /// VXGI's indirect term of the last frame alone, RGBA float, rows bottom-up, at the output's
    /// size (stretched from the rendered size below render scale 1; zeros when VXGI is off).
    std::vector<float> readIndirect() const;
    /// The voxel grid as last voxelized (empty layout before the first VXGI frame).
    const VoxelGridLayout& voxelLayout() const;
    /// The camera's cull of the last frame: its table, batches and visible counts (reading the
    /// counts waits for the GPU: for tests and benchmarks).
    const CullPass& cameraCull() const { return *m_cull; }
    CullPass& cameraCull() { return *m_cull; }
    const VoxelizePass& voxels() const { return *m_voxelize; }
    ShadowCubePass& pointShadows() { return *m_shadowCube; }
    /// What the sky looks like to VXGI's cones that leave the grid (default: the scene's sky
    /// ambient colour).
    void setConeSky(const glm::vec3& radiance) { m_coneSky = radiance; m_hasConeSky = true; }

    const FrameStats& stats() const { return m_stats; }
    /// GPU and CPU time per pass of the newest frame (a render() and its present()) whose timer
    /// queries have come back: in the editor a frame or a few behind, never waiting for the GPU.
    const FrameTimings& passTimings() const { return m_timer->results(); }
    /// The pass timer: a benchmark finishes passes or waits for a frame through it.
    gl::GpuTimer& passTimer() { return *m_timer; }
    /// Whether drawing the same view again would still refine it (VXGI's temporal accumulation
    /// has not yet reached RenderSettings::coneTemporalFrames frames): the viewport keeps
    /// repainting while this holds.
    bool needsMoreFrames() const;
    /// The next frame starts VXGI's accumulation afresh, jitter sequence included: what a video
    /// frame calls so it renders alike whatever was rendered before it.
    void restartAccumulation();
    const ConeTracePass& coneTrace() const { return *m_coneTrace; }
    glm::mat4 viewProj() const { return m_viewProj; }
    /// The G-buffer of the last frame (attachments as GbufferPass::Attachment names them).
    const GbufferPass& gbuffer() const { return *m_gbuffer; }
    /// What the renderer holds now, per subsystem, summed from its buffers', textures' and
    /// vectors' allocations: the scene copy and its GPU upload, the shadow BVH (ray-traced
    /// shadows), shadow maps, VXGI's grid and targets. What VXGI or ray-traced shadows need is
    /// given back when they are turned off (at the next render()).
    MemoryReport memoryReport() const;

private:
    /// The HDR target (plus bloom when it is on) tonemapped into `targetFbo`.
    void tonemap(GLuint targetFbo, int width, int height);
    void noteChanges(unsigned changes);
    void updateShadowBvh();

    GlCapabilities m_caps;
    RenderSettings m_settings;
    std::unique_ptr<GpuScene> m_gpu;
    std::unique_ptr<ShadowPass> m_shadow;
    std::unique_ptr<CullPass> m_cull; ///< the camera's frustum, for the G-buffer and blended draws
    std::unique_ptr<HiZPass> m_hiz;   ///< occlusion culling's depth pyramid
    std::unique_ptr<GbufferPass> m_gbuffer;
    std::unique_ptr<DeferredLightingPass> m_lighting;
    std::unique_ptr<ForwardPass> m_forward;
    /// Ray-traced shadows: the BVH of the surfaces that cast them, built when first needed and
    /// brought up to date when geometry or instances change.
    std::unique_ptr<SceneBvh> m_shadowBvh;
    std::unique_ptr<GpuSceneBvh> m_gpuShadowBvh;
    unsigned m_shadowBvhChanges = ~0u; ///< changes since the shadow BVH was last brought up to date
    /// What the cached shadow maps were drawn with; they are redrawn when this or the scene changes.
    bool m_shadowsDirty = true;
    int m_shadowMapLight = -1, m_shadowMapSize = 0;
    glm::mat4 m_prevViewProj{1.0f};
    bool m_hasPrevViewProj = false;
    bool m_sceneEdited = false; ///< instances changed since the last frame
    bool m_sceneChanged = false; ///< anything in the scene changed since the last frame
    RenderSettings m_lastTaaSettings; ///< the settings of the last TAA frame
    int m_stillConeFrames = 0;
    bool m_vxgiLastFrame = false;  ///< frames the current view has been drawn unchanged with VXGI
    std::unique_ptr<TonemapPass> m_tonemap;
    std::unique_ptr<BloomPass> m_bloom;
    std::unique_ptr<SsaoPass> m_ssao;
    std::unique_ptr<TaaPass> m_taa;
    std::unique_ptr<SsrPass> m_ssr;
    std::unique_ptr<AtmospherePass> m_atmosphere;
    std::unique_ptr<VolumetricPass> m_volumetric;
    std::unique_ptr<OitPass> m_oit; ///< order-independent transparency (RenderSettings::oit)
    bool m_taaLastFrame = false; ///< the last frame was resolved by TAA
    int m_stillTaaFrames = 0;    ///< frames TAA has resolved of the current still view
    /// The render scale's image stretched to the output when TAA does not upscale it.
    std::unique_ptr<gl::Framebuffer> m_upsampled;
    const gl::Texture* m_finalHdr = nullptr; ///< the last frame's linear image at the output's size
    std::unique_ptr<OverlayPass> m_overlay;
    bool m_voxelsDirty = true;   ///< geometry, materials, lights or instances changed since
    int m_voxelShadowLight = -2; ///< the shadow light the grid was lit with
    glm::vec3 m_voxelSky{-1.0f}; ///< the sky colour the voxel grid was lit with
    glm::vec3 m_coneSky{0.0f};
    bool m_hasConeSky = false;
    std::unique_ptr<gl::Framebuffer> m_display; ///< RGBA8 target for readDisplay()
    std::unique_ptr<ShadowCubePass> m_shadowCube;
    std::unique_ptr<VoxelizePass> m_voxelize;
    std::unique_ptr<ConeTracePass> m_coneTrace;
    FrameStats m_stats;
    std::unique_ptr<gl::GpuTimer> m_timer = std::make_unique<gl::GpuTimer>(); ///< passTimings()
    glm::mat4 m_viewProj{1.0f};
    int m_width = 0, m_height = 0;
};

} // namespace lucent
