#include "AtmosphereSky.h"

#include "Atmosphere.h"
#include "pathtrace/EnvironmentMap.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace lucent {

namespace {
constexpr float kPi = 3.14159265358979f;

/// The unit direction of texel (i, j)'s centre in the equirectangular convention.
glm::vec3 texelDirection(int i, int j, int width, int height)
{
    const float phi = 2.0f * kPi * ((float(i) + 0.5f) / float(width) - 0.5f);
    const float theta = kPi * (float(j) + 0.5f) / float(height);
    return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
}
} // namespace

void AtmosphereSky::sun(const RenderScene& scene, glm::vec3* direction, glm::vec3* irradiance)
{
    // The stand-in sun only where the renderers light the scene with it (RenderScene::useStandInSun).
    const bool lights = !scene.defaultLight || scene.useStandInSun();
    for (const shared::GpuLight& l : scene.lights)
        if (lights && int(l.positionType.w) == LIGHT_DIRECTIONAL) {
            *direction = -glm::normalize(glm::vec3(l.directionRange));
            *irradiance = glm::vec3(l.colorIntensity);
            return;
        }
    *direction = glm::normalize(glm::vec3(0.0f, 0.5f, 0.866f)); // 30 degrees up
    *irradiance = glm::vec3(3.0f);
}

glm::vec3 AtmosphereSky::radiance(const glm::vec3& d, const glm::vec3& sunDirection, const glm::vec3& sunIrradiance,
                                  const glm::vec3& ground)
{
    const glm::vec3 input = sunIrradiance * kRadianceScale;
    if (d.y >= 0.0f)
        return shared::atmosphereRadiance(d, sunDirection, input);
    // The haze on the horizon under this azimuth, as the raster's table holds it at elevation 0.
    const glm::vec2 flat(d.x, d.z);
    const float len = glm::length(flat);
    const glm::vec3 horizon = len > 1e-6f ? glm::vec3(flat.x / len, 0.0f, flat.y / len) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 haze = shared::atmosphereRadiance(horizon, sunDirection, input);
    const float t = std::clamp(-d.y / kGroundFade, 0.0f, 1.0f);
    return glm::mix(haze, ground, t * t * (3.0f - 2.0f * t)); // smoothstep, as atmosphere_sky.comp
}

std::vector<float> AtmosphereSky::equirectangular(const RenderScene& scene, int width, int height)
{
    glm::vec3 sunDirection, irradiance;
    sun(scene, &sunDirection, &irradiance);
    std::vector<float> rgb(std::size_t(width) * std::size_t(height) * 3);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const glm::vec3 c = radiance(texelDirection(i, j, width, height), sunDirection, irradiance, scene.groundAmbient);
            float* out = &rgb[(std::size_t(j) * std::size_t(width) + std::size_t(i)) * 3];
            out[0] = c.r;
            out[1] = c.g;
            out[2] = c.b;
        }
    return rgb;
}

std::shared_ptr<const EnvironmentMap> AtmosphereSky::environment(const RenderScene& scene)
{
    glm::vec3 sunDirection, irradiance;
    sun(scene, &sunDirection, &irradiance);
    struct Last
    {
        glm::vec3 sunDirection{0.0f}, irradiance{-1.0f}, ground{-1.0f};
        std::shared_ptr<const EnvironmentMap> map;
    };
    static std::mutex mutex;
    static Last last;
    const std::lock_guard<std::mutex> lock(mutex);
    if (last.map && last.sunDirection == sunDirection && last.irradiance == irradiance && last.ground == scene.groundAmbient)
        return last.map;
    std::string error;
    std::optional<EnvironmentMap> map =
        EnvironmentMap::fromTexels(kMapWidth, kMapHeight, equirectangular(scene, kMapWidth, kMapHeight), error);
    if (!map)
        return nullptr; // the size is within every limit: not reached
    last = {sunDirection, irradiance, scene.groundAmbient, std::make_shared<const EnvironmentMap>(std::move(*map))};
    return last.map;
}

glm::vec3 AtmosphereSky::ambientSky(const RenderScene& scene, int width, int height)
{
    glm::vec3 sunDirection, irradiance;
    sun(scene, &sunDirection, &irradiance);
    // E = sum of L cos(theta) dOmega over the upper half; the flat colour of that irradiance is E / pi.
    glm::dvec3 e(0.0);
    for (int j = 0; j < height / 2; ++j) {
        const double theta0 = kPi * double(j) / height, theta1 = kPi * double(j + 1) / height;
        // The band's solid angle per texel times its mean cosine: (sin^2 t1 - sin^2 t0) / 2 * dphi.
        const double weight = 0.5 * (std::sin(theta1) * std::sin(theta1) - std::sin(theta0) * std::sin(theta0)) *
                              (2.0 * kPi / width);
        for (int i = 0; i < width; ++i)
            e += glm::dvec3(radiance(texelDirection(i, j, width, height), sunDirection, irradiance, scene.groundAmbient)) * weight;
    }
    return glm::vec3(e / double(kPi));
}

} // namespace lucent
