#pragma once
// A RenderScene and its SceneBvh as the path tracer reads them: surface points with their
// material looked up (textures sampled bilinearly, sRGB decoded, KHR_texture_transform, normal
// maps in the tangent frame), the emissive triangles in a table for power-proportional sampling,
// the punctual lights and the environment (constant, or an importance-sampled EnvironmentMap).
// Both references must outlive this object.

#include "Bsdf.h"
#include "EnvironmentMap.h"
#include "PathTraceSettings.h"
#include "bvh/SceneBvh.h"
#include "scene/RenderScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace lucent {

/// Everything the integrator needs about one hit, in world space.
struct PathTraceSurface
{
    glm::vec3 position{0.0f};
    glm::vec3 geometricNormal{0.0f}; ///< unit, the front side of the triangle (glTF winding)
    glm::vec3 shadingNormal{0.0f};   ///< unit, interpolated and normal-mapped, on the front side
    glm::vec3 baseColor{1.0f};
    float opacity = 1.0f; ///< base colour alpha for ALPHA_BLEND, 0 or 1 after the MASK cutoff
    float metallic = 0.0f;
    float roughness = 1.0f;
    glm::vec3 emission{0.0f};
    float ior = 1.5f;
    glm::vec3 specularColor{1.0f};
    float specularWeight = 1.0f;
    float transmission = 0.0f;
    bool thinWalled = true;          ///< no KHR_materials_volume (thickness 0): no medium behind it
    glm::vec3 attenuation{0.0f};     ///< the volume's Beer-Lambert coefficient per world unit
    bool doubleSided = false;
    bool unlit = false;
};

struct PathTraceLightSample
{
    glm::vec3 direction{0.0f}; ///< unit, from the shaded point towards the light
    float distance = 0.0f;     ///< to the light point; INFINITY for the sun and the environment
    glm::vec3 radiance{0.0f};  ///< arriving along direction, before the BSDF and the cosine
    float pdf = 0.0f;          ///< solid angle, selection included; 0 for delta lights
    bool delta = false;        ///< punctual: no BSDF ray can hit it, no MIS
    float offsetScale = 0.0f;  ///< the light point's position scale (shared::offsetRay)
};

class PathTraceScene
{
public:
    PathTraceScene(const RenderScene& scene, const SceneBvh& bvh, const PathTraceSettings& settings);

    const RenderScene& scene() const { return scene_; }
    const SceneBvh& bvh() const { return bvh_; }
    /// The constant environment radiance; with an image environment its mean radiance (what
    /// light selection weighs it by). Zero: no environment.
    const glm::vec3& environment() const { return environment_; }
    /// The image environment, or null when the environment is constant (a uniform map too).
    const EnvironmentMap* environmentMap() const { return environmentMap_.get(); }
    /// Radiance arriving from the unit direction dir out of the environment.
    glm::vec3 environmentRadiance(const glm::vec3& dir) const;
    bool hasAlphaMaterials() const { return hasAlpha_; }
    /// The meshes with a material that is not opaque (alpha blend or mask): shadow rays test the
    /// others by any-hit and step hit by hit only through these. The SceneBvh's own split, the
    /// one its merged trees are built by, so those masked queries walk them whole.
    const SceneBvh::MeshMask& alphaMeshes() const { return bvh_.seeThroughMeshes(); }
    std::size_t emissiveTriangleCount() const { return emissive_.size(); }
    std::size_t punctualLightCount() const { return lights_.size(); }

    struct EmissiveTriangle
    {
        glm::vec3 p0, e1, e2; ///< world space
        glm::vec3 normal;     ///< unit, front side
        std::uint32_t instance, mesh, meshTriangle;
        std::int32_t material;
    };
    // What light selection reads, for backends that mirror samplePunctualLight and
    // sampleAreaLight (GpuPathTracer).
    const std::vector<shared::GpuLight>& lights() const { return lights_; }
    const std::vector<EmissiveTriangle>& emissiveTriangles() const { return emissive_; }
    const std::vector<float>& emissiveCdf() const { return emissiveCdf_; }
    const std::vector<float>& emissionWeights() const { return emissionWeight_; }
    /// CPU bytes of what it keeps besides the scene and the BVH it reads (instance frames,
    /// lights, emissive triangles and their distribution).
    std::size_t bytes() const
    {
        return frames_.capacity() * sizeof(InstanceFrame) +
               lights_.capacity() * sizeof(shared::GpuLight) + emissive_.capacity() * sizeof(EmissiveTriangle) +
               (emissiveCdf_.capacity() + emissionWeight_.capacity()) * sizeof(float);
    }
    float emissiveTotal() const { return emissiveTotal_; }

    /// Fills `surface` for a hit of the scene BVH; rng draws nothing here.
    void surface(const SceneBvhHit& hit, PathTraceSurface& surface) const;
    /// Linear RGBA of texture `index` at uv (bilinear, the sampler's wrap modes, sRGB decoded).
    glm::vec4 sampleTexture(int index, glm::vec2 uv) const;

    // Next-event estimation draws two kinds of samples at each path vertex. Punctual lights
    // cannot be hit by BSDF rays and cost one shadow ray each, so up to kAllPunctualLights of
    // them are all sampled (no selection noise: a scene lit by a sun and a sky no longer sends
    // half its shadow rays to each and doubles them); beyond that one is picked uniformly. The
    // area lights (all emissive triangles together, the environment) get one sample, the kind
    // chosen by its estimated power, a triangle by its power: these pdfs enter MIS.
    static constexpr int kAllPunctualLights = 8;
    /// Punctual light samples per vertex: every light up to kAllPunctualLights, else one.
    int punctualSampleCount() const;
    /// Punctual sample `k` (< punctualSampleCount()) at p; u picks the light when there are more
    /// than kAllPunctualLights.
    bool samplePunctualLight(int k, float u, const glm::vec3& p, PathTraceLightSample& out) const;
    /// One area-light sample from the point p: u.x chooses emission or an image environment and
    /// the triangle, (u.y, u.z) the point. A constant environment is left to BSDF sampling:
    /// false where u.x would pick it.
    bool sampleAreaLight(const glm::vec3& p, const glm::vec3& u, PathTraceLightSample& out) const;
    /// The probability that sampleAreaLight picks the emissive triangles (else the environment).
    float emissiveSelectProbability() const { return emissiveSelect_; }
    /// The solid-angle pdf with which sampleAreaLight would have chosen the emissive hit point
    /// seen from a distance `distance` at cosine `cosLight` on a triangle of `material`.
    float emissivePdf(int material, float distance, float cosLight) const;
    /// The pdf with which sampleAreaLight would have chosen the environment direction dir: an
    /// image environment's by its own distribution (EnvironmentMap::pdf); 0 for a constant one,
    /// which it never samples (so BSDF rays that reach it count in full).
    float environmentPdf(const glm::vec3& dir) const;

private:
    struct InstanceFrame
    {
        glm::mat3 linear, normal; ///< world matrix's linear part and its inverse transpose
    };

    /// Surface attributes at barycentrics (u, v) of triangle meshTriangle of mesh in instance.
    void interpolate(std::uint32_t instance, std::uint32_t mesh, std::uint32_t meshTriangle, float u, float v,
                     PathTraceSurface& s, glm::vec3 geometricNormal) const;
    glm::vec3 emissionAt(const EmissiveTriangle& t, glm::vec2 barycentric) const;
    glm::vec2 slotUv(const shared::GpuMaterial& m, int slot, glm::vec2 uv0, glm::vec2 uv1) const;
    float materialEmissionWeight(int material) const;

    const RenderScene& scene_;
    const SceneBvh& bvh_;
    glm::vec3 environment_{0.0f};
    std::shared_ptr<const EnvironmentMap> environmentMap_;
    bool hasAlpha_ = false;
    std::vector<InstanceFrame> frames_;
    std::vector<shared::GpuLight> lights_;
    std::vector<EmissiveTriangle> emissive_;
    std::vector<float> emissiveCdf_;        ///< inclusive prefix sums of triangle power, last = 1
    std::vector<float> emissionWeight_;     ///< per material: luminance of emission (texture mean)
    float emissiveTotal_ = 0.0f;            ///< sum of weight * area over emissive triangles
    float srgbToLinear_[256];
    float emissiveSelect_ = 0.0f; ///< probability of the emissive set among the area lights
};

} // namespace lucent
