#pragma once
// Progressive accumulation of a path-traced image: the linear radiance sum per pixel and the
// auxiliary images a denoiser wants (first-hit albedo, shading normal, camera distance), all
// plain float RGB (depth: one float), rows top-down. Every pixel has the same sample count.
// The emission seen directly (the camera ray's first hit, or unlit surfaces) is also kept on
// its own: it carries no sampling noise, and a denoiser filters the rest and adds it back, so
// a bright light is never smeared into the surface beside it.
// Optionally the traversal heat: per pixel, the BVH nodes the camera ray's closest-hit queries
// entered and the triangles they tested (SceneBvh's counting traversal, or the GPU's).

#include "Sampling.h"

#include <glm/glm.hpp>

#include <vector>

namespace lucent {

class Film
{
public:
    /// `heat`: the film keeps the traversal heat sums too (addHeat, heatImage).
    Film(int width, int height, bool heat = false);

    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }
    void clear();

    /// Adds one sample to pixel (x, y): called once per pixel per pass, then finishPass().
    void add(int x, int y, const glm::vec3& radiance, const glm::vec3& albedo, const glm::vec3& normal, float depth)
    {
        std::size_t i = std::size_t(y) * width_ + x;
        radiance_[i] += radiance;
        const float l = shared::luminance(radiance);
        luminanceSquares_[i] += l * l;
        albedo_[i] += albedo;
        normal_[i] += normal;
        depth_[i] += depth;
    }
    /// The part of this pass's radiance sample at (x, y) that is directly seen emission.
    void addEmission(int x, int y, const glm::vec3& emission) { emission_[std::size_t(y) * width_ + x] += emission; }
    /// The heat of pixel (x, y)'s sample in this pass; a film without heat ignores it.
    void addHeat(int x, int y, float nodes, float triangles)
    {
        if (!heat_.empty())
            heat_[std::size_t(y) * width_ + x] += glm::vec2(nodes, triangles);
    }
    /// Sets pixel (x, y)'s sum of squared sample luminances, for a caller that adds sums, not
    /// samples (the GPU backend's film): add() would square the sum.
    void setLuminanceSquareSum(int x, int y, float sum) { luminanceSquares_[std::size_t(y) * width_ + x] = sum; }
    void finishPass() { ++samples_; }
    bool hasHeat() const { return !heat_.empty(); }
    /// Bytes of its sums as allocated.
    std::size_t bytes() const;

    glm::vec3 radiance(int x, int y) const;
    /// Means over the samples so far, interleaved RGB floats (depth: one float per pixel).
    std::vector<float> radianceImage() const;
    std::vector<float> albedoImage() const;
    std::vector<float> normalImage() const; ///< world space, unit where a surface was hit, else 0
    std::vector<float> depthImage() const;  ///< distance along the camera ray; 0 where nothing was hit
    std::vector<float> emissionImage() const; ///< the directly seen emission within radianceImage()
    /// Per pixel, the variance of its mean luminance estimated from its samples (the sample
    /// variance over the sample count): how noisy the pixel still is, which falls as 1/spp.
    /// Empty before kMinVarianceSamples samples, when the estimate is itself mostly noise (at 4
    /// samples it filtered the Cornell box 1.6% darker; the spatial estimate serves there).
    std::vector<float> luminanceVarianceImage() const;
    static constexpr int kMinVarianceSamples = 16;
    /// Means over the samples: nodes entered, triangles tested (two floats per pixel); empty
    /// without heat.
    std::vector<float> heatImage() const;

private:
    std::vector<float> mean(const std::vector<glm::vec3>& sums, bool normalise) const;

    int width_, height_;
    int samples_ = 0;
    std::vector<glm::vec3> radiance_, albedo_, normal_, emission_;
    std::vector<float> depth_;
    std::vector<float> luminanceSquares_; ///< per pixel, the sum of its samples' luminance squared
    std::vector<glm::vec2> heat_; ///< empty when the film keeps no heat
};

} // namespace lucent
