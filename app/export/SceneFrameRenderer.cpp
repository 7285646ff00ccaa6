#include "SceneFrameRenderer.h"

#include "Renderer.h"
#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "denoise/Denoiser.h"
#include "document/AnimationEvaluator.h"
#include "document/RenderSceneBuilder.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/FilmFile.h"
#include "scene/AtmosphereSky.h"

#include <algorithm>
#include <stdexcept>

namespace lucent {

struct SceneFrameRenderer::Raster
{
    EglContext context;
    Renderer renderer{findShaderRoot()};
    bool uploaded = false;
};

struct SceneFrameRenderer::Traced
{
    Film film;
    std::vector<float> denoised; ///< interleaved RGB, rows top-down; empty without --denoise

    /// What the frame shows: the denoised radiance when there is one, else the film's own.
    const std::vector<float>* beauty() const { return denoised.empty() ? nullptr : &denoised; }
};

SceneFrameRenderer::SceneFrameRenderer(const Scene& scene, const FrameRenderSettings& settings)
    : m_scene(scene), m_settings(settings)
{
    if (settings.method != "raster" && settings.method != "vxgi" && settings.method != "pt")
        throw std::runtime_error("unknown render method \"" + settings.method + "\" (raster, vxgi or pt)");
    if (settings.animation >= int(scene.animations.size()))
        throw std::runtime_error("the scene has no animation " + std::to_string(settings.animation));
    // Without a scene camera the framing is one for the whole video (the scene at rest): worked
    // out once here, not for every frame; a camera name that matches none fails here too.
    if (RenderCamera posed; !RenderSceneBuilder::sceneCamera(scene, settings.cameraName, &posed))
        m_framing = RenderSceneBuilder::renderCamera(scene, settings.cameraName, Pose());
    if (settings.method != "pt") {
        m_raster = std::make_unique<Raster>();
        // The frames look as the viewport draws the scene: its saved render settings (bloom,
        // TAA, the atmosphere, exposure, ...), the method and the export's options over them.
        RenderSettings& rs = m_raster->renderer.settings();
        rs = scene.editor.render;
        rs.vxgi = settings.method == "vxgi";
        rs.rayTracedShadows = rs.rayTracedShadows || settings.rayTracedShadows;
        if (settings.voxelResolution > 0)
            rs.voxels.resolution = settings.voxelResolution;
    }
}

SceneFrameRenderer::~SceneFrameRenderer() = default;

/// Tonemapped rows top-down (the path tracer's) to bottom-up (GL's, what the writers take).
static std::vector<std::uint8_t> flipRows(const std::vector<std::uint8_t>& rgba, int width, int height)
{
    std::vector<std::uint8_t> out(rgba.size());
    const std::size_t row = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(rgba.begin() + std::ptrdiff_t(row * y), row, out.begin() + std::ptrdiff_t(row * (height - 1 - y)));
    return out;
}

void SceneFrameRenderer::draw(int index, double seconds)
{
    Pose pose;
    if (m_settings.animation >= 0)
        pose = AnimationEvaluator::evaluate(m_scene, m_scene.animations[m_settings.animation], float(seconds));
    RenderScene rs = RenderSceneBuilder::build(m_scene, &pose);
    const RenderCamera camera = m_framing ? *m_framing : RenderSceneBuilder::renderCamera(m_scene, m_settings.cameraName, pose);
    const int w = m_settings.width, h = m_settings.height;
    if (m_raster) {
        Renderer& renderer = m_raster->renderer;
        // The whole scene the first time; then what a pose changes.
        unsigned changes = RenderChangeAll;
        if (m_raster->uploaded)
            changes = RenderChangeInstances | RenderChangeLights |
                      (RenderSceneBuilder::deforms(m_scene) ? unsigned(RenderChangeGeometry) : 0u);
        renderer.updateScene(std::move(rs), changes);
        m_raster->uploaded = true;
        renderer.restartAccumulation();
        renderer.render(camera, w, h);
        while (renderer.needsMoreFrames())
            renderer.render(camera, w, h);
        return;
    }
    SceneBvhOptions bvhOptions;
    bvhOptions.mergeForCpu = true; // for the CPU tracer below
    SceneBvh bvh(bvhOptions);
    bvh.build(rs);
    PathTraceSettings pt;
    if (m_scene.editor.render.atmosphere)
        pt.environmentMap = AtmosphereSky::environment(rs); // the sky the raster draws
    pt.maxBounces = m_settings.maxBounces;
    pt.seed = unsigned(index); // per frame, independent of the order frames are rendered in
    PathTraceScene pts(rs, bvh, pt);
    CpuPathTracer tracer(pts, camera, w, h, pt);
    for (int s = 0; s < m_settings.samples; ++s)
        tracer.renderPass();
    auto traced = std::make_unique<Traced>(Traced{tracer.film(), {}});
    if (m_settings.denoise) {
        const Film& film = traced->film;
        auto image = [&](std::vector<float> rgb) { return DenoiseImage(w, h, std::move(rgb)); };
        Denoiser denoiser;
        DenoiseResult d = denoiser.denoise(image(film.radianceImage()), image(film.albedoImage()),
                                           image(film.normalImage()), image(film.emissionImage()),
                                           film.luminanceVarianceImage());
        traced->denoised = std::move(d.image.rgb);
    }
    m_traced = std::move(traced);
}

std::vector<std::uint8_t> SceneFrameRenderer::render(int index, double seconds)
{
    draw(index, seconds);
    if (m_raster)
        return m_raster->renderer.readDisplay();
    // The document's display transform, as the viewport and the path-trace dock show it.
    const RenderSettings& display = m_scene.editor.render;
    return flipRows(tonemapFilm(m_traced->film, display.exposure, m_traced->beauty(), display.tonemapper), m_settings.width,
                    m_settings.height);
}

std::vector<float> SceneFrameRenderer::renderLinear(int index, double seconds)
{
    draw(index, seconds);
    const std::size_t w = std::size_t(m_settings.width), h = std::size_t(m_settings.height);
    if (m_raster) {
        std::vector<float> rgba = m_raster->renderer.readLinear();
        // The HDR target's alpha is whatever the passes left there, not coverage.
        for (std::size_t i = 3; i < rgba.size(); i += 4)
            rgba[i] = 1.0f;
        return rgba;
    }
    const std::vector<float>* beauty = m_traced->beauty();
    const std::vector<float> rgb = beauty ? *beauty : m_traced->film.radianceImage();
    // Film rows top-down into RGBA rows bottom-up, the order render() and the GL read give.
    std::vector<float> rgba(w * h * 4, 1.0f);
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x)
            std::copy_n(&rgb[(y * w + x) * 3], 3, &rgba[((h - 1 - y) * w + x) * 4]);
    return rgba;
}

} // namespace lucent
