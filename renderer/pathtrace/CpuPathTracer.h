#pragma once
// Unidirectional path tracing on the CPU: next-event estimation towards one light per vertex
// (emissive triangles by power, punctual lights, the constant environment) combined with BSDF
// sampling by multiple importance sampling (power heuristic). Progressive: renderPass() adds
// one sample to every pixel, split into tiles over std::threads. Each sample's random numbers
// depend only on (pixel, pass, bounce, seed), so the image is the same for any thread count.

#include "Film.h"
#include "PathTraceScene.h"
#include "PathTraceSettings.h"

#include <atomic>
#include <cstdint>
#include <vector>

namespace lucent {

class CpuPathTracer
{
public:
    CpuPathTracer(const PathTraceScene& scene, const RenderCamera& camera, int width, int height,
                  const PathTraceSettings& settings);

    /// Adds one sample per pixel. Returns false (and leaves the film as it was) when cancel()
    /// was called during the pass.
    bool renderPass();
    /// Thread-safe: makes a running renderPass() return early. Cleared by the next renderPass().
    void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
    void restart() { film_.clear(); }

    const Film& film() const { return film_; }
    const PathTraceSettings& settings() const { return settings_; }
    /// Rays traced so far (closest hit and shadow), for samples-per-second figures.
    std::uint64_t rayCount() const { return rays_; }

private:
    struct PixelSample
    {
        glm::vec3 radiance{0.0f}, albedo{0.0f}, normal{0.0f};
        glm::vec3 emission{0.0f}; ///< the part of radiance that is directly seen emission
        float depth = 0.0f;
        BvhTraversalStats heat; ///< with settings.traversalHeat: the camera ray's closest-hit queries
    };

    void renderTile(int tile, std::uint32_t pass, std::uint64_t& rays);
    PixelSample tracePixel(int x, int y, std::uint32_t pass, std::uint64_t& rays) const;
    float sampleFilter(float u) const;
    /// Fraction of light that gets through along a shadow ray (alpha-blended surfaces let part of it).
    float transmittance(BvhRay ray, std::uint64_t& rays) const;
    /// Adds what the closest-hit query of `ray` costs to `heat`: a counting traversal beside
    /// the one whose hit shades the path, so the image cannot change with the heat on.
    void countHeat(const BvhRay& ray, BvhTraversalStats& heat) const;

    const PathTraceScene& scene_;
    RenderCamera camera_;
    glm::mat4 cameraToWorld_;
    PathTraceSettings settings_;
    Film film_;
    std::vector<PixelSample> pass_;
    std::vector<float> filterCdf_; ///< Blackman-Harris over [-width/2, width/2], inclusive sums
    std::vector<float> filterInverse_; ///< pixel offset at evenly spaced CDF values
    int tilesX_ = 0, tilesY_ = 0;
    std::atomic<int> nextTile_{0};
    std::atomic<bool> cancelled_{false};
    std::uint64_t rays_ = 0;
};

} // namespace lucent
