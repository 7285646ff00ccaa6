#pragma once
// Loads a scene (or the built-in one) and renders one rasterized frame on a headless EGL
// context. Shared by `lucent render`, the tests and, later, video export.

#include "document/Scene.h"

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
};

/// Returns an empty string on success, else the error.
std::string renderSceneToFile(const Scene& scene, const HeadlessRenderRequest& request);

} // namespace lucent
