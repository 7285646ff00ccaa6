#pragma once
// The atmosphere's sky on the CPU (shaders/shared/Atmosphere.h, the same integral the raster
// sky's table holds): as an equirectangular environment for the path tracer, so that with the
// atmosphere on both renderers see one sky, and as the flat sky colour the raster's ambient term
// and VXGI's escaping cones take in its place.
#include "scene/RenderScene.h"

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace lucent {

class EnvironmentMap;

class AtmosphereSky
{
public:
    /// The scattering's input: the sun's irradiance times this, so that the sky is about as
    /// bright as the flat sky colours scenes are lit for (the built-in scene's sun of 4 gives a
    /// zenith of about (0.07, 0.12, 0.16)).
    static constexpr float kRadianceScale = 1.5f;
    /// Directions below the horizon fade from the horizon's haze into the ground colour over
    /// this much of -y.
    static constexpr float kGroundFade = 0.1f;

    /// Towards the sun and its irradiance: the scene's first directional light, or a sun 30
    /// degrees up of irradiance 3 when it has none.
    static void sun(const RenderScene& scene, glm::vec3* direction, glm::vec3* irradiance);
    /// Radiance arriving from unit direction d (y up), as AtmospherePass draws it: the
    /// scattering above the horizon; below it, the horizon's haze fading into `ground`.
    static glm::vec3 radiance(const glm::vec3& d, const glm::vec3& sunDirection, const glm::vec3& sunIrradiance,
                              const glm::vec3& ground);
    /// The sky of `scene` as width x height linear RGB texels, top row first, in EnvironmentMap's
    /// equirectangular convention (shaders/shared/EnvironmentSampling.h), texel centres sampled.
    static std::vector<float> equirectangular(const RenderScene& scene, int width, int height);
    /// The same as the path tracer's importance-sampled environment, kMapWidth x kMapHeight
    /// (1.4 degrees a texel: the ground's fade below the horizon spans four rows). The last map
    /// is kept and handed out again while the sun and the ground colour are the same: the dock
    /// restarts its trace at every camera move (on the UI thread) and video export asks once
    /// a frame, where a new map takes tens of milliseconds.
    static constexpr int kMapWidth = 256, kMapHeight = 128;
    static std::shared_ptr<const EnvironmentMap> environment(const RenderScene& scene);
    /// The flat sky colour that gives an upward-facing surface the same irradiance as the sky
    /// above the horizon (its cosine-weighted mean), sampled on a width x height grid.
    static glm::vec3 ambientSky(const RenderScene& scene, int width = 64, int height = 32);
};

} // namespace lucent
