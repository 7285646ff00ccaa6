#pragma once
// What a path-traced image is computed with. Shared by the backends and the headless command.

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>

namespace lucent {

class EnvironmentMap;

enum class PixelFilter {
    Box,            ///< uniform over the pixel
    BlackmanHarris, ///< separable Blackman-Harris window of filterWidth pixels, importance sampled
};

struct PathTraceSettings
{
    /// Bounces after the first hit: 0 = direct light only (camera -> surface -> light).
    int maxBounces = 8;
    /// Bounces after which Russian roulette may end a path (by its throughput); < 0: never.
    int russianRouletteDepth = 3;
    /// Largest luminance one sample may add through an indirect bounce (firefly clamp); 0: off,
    /// which keeps the estimate unbiased.
    float clampIndirect = 0.0f;
    PixelFilter filter = PixelFilter::BlackmanHarris;
    float filterWidth = 1.5f; ///< pixels, for Blackman-Harris
    /// Thin lens: radius of the aperture in scene units (0 = pinhole) and the distance in focus.
    float apertureRadius = 0.0f;
    float focusDistance = 1.0f;
    std::uint32_t seed = 0;
    int threads = 0;      ///< 0: all hardware threads
    int tileSize = 16;    ///< pixels per tile side
    /// Constant environment radiance; unset: the scene's sky colour (RenderScene::skyAmbient).
    std::optional<glm::vec3> environment;
    /// An image environment (lat-long HDR, importance sampled); when set it replaces
    /// `environment`. Shared: a large map is loaded once for any number of renders.
    std::shared_ptr<const EnvironmentMap> environmentMap;
    /// The builder's default sun stands in for missing lights. A scene lit by its own emissive
    /// surfaces has lights, so the sun is left out there unless this is set.
    bool defaultLightWithEmission = false;
    /// Count the BVH nodes entered and triangles tested by each camera ray's closest-hit queries
    /// into the film's heat AOV. The image is the same either way; on the CPU it costs a second,
    /// counting traversal per camera ray, on the GPU a counting variant of the first bounce.
    bool traversalHeat = false;
    /// GPU backend: between bounces, order the live paths by a key of their next ray (its
    /// origin's cell in a 4 x 4 x 4 grid over the scene box, under its direction's octant: 512
    /// keys) with a counting sort, so that a wave's rays start near one another and head the
    /// same way (IDKEngine's coherence measure). The image is the same: only the order of the
    /// work changes. The CPU backend traces a path at a time and ignores it.
    bool sortRays = false;
};

} // namespace lucent
