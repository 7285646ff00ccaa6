#pragma once
// CPU ray queries on a Bvh built over `triangles` (the same span the builder saw).

#include "Bvh.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <span>

namespace lucent {

struct BvhRay
{
    glm::vec3 origin;
    glm::vec3 direction; ///< need not be normalised; t is in units of its length
    float tMin = 0.0f;
    float tMax = INFINITY;
};

struct BvhHit
{
    float t = INFINITY;
    float u = 0, v = 0; ///< barycentric weights of the triangle's v1 and v2
    std::uint32_t triangle = ~0u;
    bool hit() const { return triangle != ~0u; }
};

/// The nearest hit in (ray.tMin, min(ray.tMax, hit.t)); `hit` is updated and true returned only
/// when one is found, so several BLASes can be queried in turn with one BvhHit.
bool intersectClosest(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit);

/// What one traversal did: the traversal heat AOV's figures.
struct BvhTraversalStats
{
    std::uint32_t nodes = 0;     ///< nodes entered (the root included when the ray enters its box)
    std::uint32_t triangles = 0; ///< ray/triangle tests
};

/// intersectClosest that also adds what it did to `stats`: the same traversal compiled with
/// counters (the one above has none), so the hit is the same.
bool intersectClosest(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit,
                      BvhTraversalStats& stats);

/// Whether anything lies in (ray.tMin, ray.tMax): shadow rays, stopping at the first hit.
bool intersectAny(const Bvh& bvh, std::span<const BvhTriangle> triangles, const BvhRay& ray);

/// The reference the tests hold the tree to: every triangle tested in index order with the same
/// watertight test, so on equal distances the lowest index wins.
bool intersectBruteForce(std::span<const BvhTriangle> triangles, const BvhRay& ray, BvhHit& hit);

} // namespace lucent
