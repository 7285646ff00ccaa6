#pragma once
// Loads a scene (or the built-in one) and renders one rasterized frame on a headless EGL
// context. Shared by `lucent render`, the tests and, later, video export.

#include "document/Scene.h"

#include <glm/vec3.hpp>

#include <string>

namespace lucent {

struct HeadlessRenderRequest
{
    int width = 1280;
    int height = 720;
    std::string cameraName; ///< empty: the scene's first camera, else a framing of the bounds
    std::string output;     ///< .exr: linear radiance; anything else: tonemapped sRGB
    int animation = -1;     ///< index of the animation to pose the scene with, -1: none
    float time = 0.0f;      ///< seconds into that animation
    /// "raster" (default: direct light and the ambient term), "vxgi" (direct light and voxel
    /// cone traced indirect light) or "pt" (path traced; see PathTraceRender.h).
    std::string method = "raster";
    int voxelResolution = 0;         ///< vxgi: voxels along the grid's longest side, 0: default
    bool hasGridBounds = false;      ///< vxgi: gridMin/gridMax instead of the scene's box
    glm::vec3 gridMin{0.0f}, gridMax{0.0f};
    std::string backend = "cpu"; ///< pt: "cpu" or "gpu" (the GL 4.5 compute wavefront)
    int samples = 64;          ///< pt: samples per pixel, unless seconds > 0
    double seconds = 0.0;      ///< pt: render passes until this much time has passed
    int maxBounces = 8;        ///< pt: bounces after the first hit, 0 = direct light only
    unsigned seed = 0;         ///< pt
    bool hasEnvironment = false;
    float environment[3] = {0, 0, 0}; ///< pt: constant environment radiance instead of the sky colour
    std::string environmentFile;      ///< pt: an equirectangular .hdr/.exr instead (EnvironmentMap)
    float environmentStrength = 1.0f; ///< pt: multiplies the environment (colour, image or sky)
    float environmentRotation = 0.0f; ///< pt: degrees about +Y (a Blender Mapping node's Z rotation)
    bool heat = false; ///< pt: the traversal heat AOV into the EXR (heat.nodes, heat.triangles)
    bool sortRays = false; ///< pt on the GPU: the live paths sorted by their next ray between bounces
    bool denoise = false; ///< pt: write the denoised image (OIDN if found, else the built-in filter)
    /// raster/vxgi: the render settings (`lucent render`: the file's saved ones, or the defaults
    /// with --default-settings, changed by the command's options); vxgi comes from the method,
    /// and the voxel grid's resolution and bounds from the fields above where set. Every method's
    /// PNG takes its exposure and tonemapper.
    RenderSettings render;
};

/// Returns an empty string on success, else the error.
std::string renderSceneToFile(const Scene& scene, const HeadlessRenderRequest& request);

} // namespace lucent
