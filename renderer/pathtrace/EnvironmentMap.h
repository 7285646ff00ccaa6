#pragma once
// An HDR environment for the path tracer: an equirectangular (latitude-longitude) linear-RGB image
// with +Y up, mapped as Blender's equirectangular Environment Texture maps it after the glTF
// importer's axis change (the image centre looks along +X, u = 0.75 along +Z, the top row is
// +Y; shaders/shared/EnvironmentSampling.h states the mapping exactly), so a Cycles comparison can
// use the same file. Radiance is looked up bilinearly; directions are importance sampled from a
// piecewise-constant distribution over texels weighted by luminance x solid angle (a marginal CDF
// over rows, a conditional CDF per row). The arithmetic is the shared header's, so the GPU
// backend, reading table() from a buffer, samples exactly as this class does.
//
// Memory: 16 bytes per texel (RGB and one conditional CDF entry) plus 4 per row.

#include "EnvironmentSampling.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace lucent {

class EnvironmentMap
{
public:
    /// Sides and texel count beyond which an image is refused (a 16384 x 8192 map is 2 GiB here).
    static constexpr int kMaxSide = 65536;
    static constexpr std::size_t kMaxTexels = std::size_t(1) << 27;

    struct Sample
    {
        glm::vec3 direction{0.0f}; ///< unit, world space, towards the environment
        glm::vec3 radiance{0.0f};  ///< arriving along -direction, strength applied
        float pdf = 0.0f;          ///< solid angle; 0: nothing to sample
    };

    /// The same radiance from every direction (one texel).
    static EnvironmentMap constant(const glm::vec3& radiance);
    /// width x height linear RGB texels, top row first (3 floats each). Non-finite and negative
    /// values become 0. Returns nothing and sets `error` for a size outside the limits or data of
    /// the wrong length.
    static std::optional<EnvironmentMap> fromTexels(int width, int height, std::vector<float> rgb, std::string& error);
    /// An image OpenImageIO reads (.hdr, .exr, ...): its first three channels (one channel:
    /// grey), first subimage. Returns nothing and sets `error` when the file is missing, not an
    /// image, too large, or fails to decode.
    static std::optional<EnvironmentMap> load(const std::string& path, std::string& error);

    int width() const { return params_.width; }
    int height() const { return params_.height; }

    /// Multiplies the radiance (the pdf is unchanged). Non-finite or negative values give 0.
    void setStrength(float strength);
    float strength() const { return params_.strength; }
    /// Turns the map about +Y by `radians` (a Blender Mapping node's Z rotation).
    void setRotation(float radians);

    /// Every texel the same: the map is a constant colour, constantRadiance() (strength applied).
    bool isConstant() const { return constant_; }
    glm::vec3 constantRadiance() const;
    /// No texel emits: nothing to sample, radiance 0 everywhere.
    bool isBlack() const { return black_; }
    /// The radiance averaged over the sphere (texels by their solid angle), strength applied:
    /// what a constant environment of the same power would be.
    glm::vec3 meanRadiance() const { return mean_ * params_.strength; }

    /// Radiance arriving from the unit world direction `direction`, strength applied.
    glm::vec3 radiance(const glm::vec3& direction) const;
    /// Solid-angle density of sample() at the unit world direction `direction`.
    float pdf(const glm::vec3& direction) const;
    /// A direction for two uniform numbers in [0, 1).
    Sample sample(const glm::vec2& u) const;

    /// What the shared functions and a GPU buffer read (layout in EnvironmentSampling.h).
    const shared::EnvironmentParams& params() const { return params_; }
    const std::vector<float>& table() const { return table_; }

private:
    EnvironmentMap() = default;
    /// Builds both CDFs from the texels at the front of table_ (sized for them already).
    void buildDistribution();

    shared::EnvironmentParams params_{1, 1, 1.0f, 1.0f, 0.0f};
    std::vector<float> table_;
    glm::vec3 mean_{0.0f};
    bool constant_ = false;
    bool black_ = true;
};

} // namespace lucent
