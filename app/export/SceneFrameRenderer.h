#pragma once
// Renders a scene frame by frame for video export, with one method for all frames: the scene
// posed by an animation at each frame's time, seen through the scene's camera (animated with
// it) or a framing of the first frame. The GL context, renderer and programs live as long as
// this object, so frames after the first cost only their own work. Every frame is rendered
// from scratch (VXGI's accumulation and the path tracer's seed restart per frame), so a frame
// comes out the same whichever frames were rendered before it: shards of a range assemble
// into the same video as one run. The frames take the scene's saved render settings (its
// effects, exposure and tonemapper; with the atmosphere, its sky as the path tracer's
// environment), the method and these settings' options over them, so an export looks as the
// viewport does.

#include "document/Scene.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lucent {

struct FrameRenderSettings
{
    std::string method = "raster"; ///< raster, vxgi or pt
    int width = 1280, height = 720;
    int animation = -1;          ///< the clip that poses the scene, -1: none (a still scene)
    std::string cameraName;      ///< empty: the scene's first camera, else a framing
    int samples = 64;            ///< pt: samples per pixel
    int maxBounces = 8;          ///< pt
    bool denoise = false;        ///< pt
    bool rayTracedShadows = false; ///< raster, vxgi
    int voxelResolution = 0;     ///< vxgi: 0 keeps the default
};

class SceneFrameRenderer
{
public:
    /// Throws std::runtime_error when the method is unknown or GL cannot start.
    SceneFrameRenderer(const Scene& scene, const FrameRenderSettings& settings);
    ~SceneFrameRenderer();

    /// Frame `index` at `seconds` into the animation: tonemapped sRGB RGBA8, rows bottom-up.
    std::vector<std::uint8_t> render(int index, double seconds);
    /// The same frame before tonemapping: linear scene-referred radiance, RGBA float (alpha 1),
    /// rows bottom-up. raster and vxgi: the renderer's HDR target; pt: the accumulated radiance,
    /// denoised when the settings ask. render() is this image through the display transform.
    std::vector<float> renderLinear(int index, double seconds);

private:
    struct Raster;
    struct Traced;
    /// Poses and renders frame `index`: raster and vxgi into the renderer's HDR target, pt into
    /// m_traced. Shared by render() and renderLinear(), so both give the same frame.
    void draw(int index, double seconds);

    const Scene& m_scene;
    FrameRenderSettings m_settings;
    std::unique_ptr<Raster> m_raster; ///< the GL context and renderer of raster and vxgi
    std::unique_ptr<Traced> m_traced; ///< pt: the last frame drawn
    std::optional<RenderCamera> m_framing; ///< without a scene camera: the scene at rest, framed
};

} // namespace lucent
