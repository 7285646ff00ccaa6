#pragma once
// Triangle sets and rays for the BVH tests: world-space triangles of glTF scenes, generated
// pathological meshes, random rays, and the brute-force answers to compare the tree against.

#include "bvh/Bvh.h"
#include "bvh/BvhTraversal.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lucent::bvhtest {

/// Every instance's triangles transformed to world space; empty when the file fails to load.
std::vector<BvhTriangle> loadSceneTriangles(const std::string& path);

/// A closed sphere (subdivided icosahedron) whose triangles share vertices bit for bit.
std::vector<BvhTriangle> closedSphere(int subdivisions, glm::vec3 centre, float radius);
/// A grid of quads in the z = 0 plane, two triangles each, sharing vertices.
std::vector<BvhTriangle> planeGrid(int cells, glm::vec3 origin, float size);
/// Overlapping random triangles of every orientation in a cube of side `extent` at `origin`.
std::vector<BvhTriangle> triangleSoup(int count, glm::vec3 origin, float extent, std::uint32_t seed);
/// Long thin triangles (width about 1e-5 of the length) in many directions.
std::vector<BvhTriangle> slivers(int count, std::uint32_t seed);
/// A soup in which every other triangle is degenerate (repeated or collinear vertices).
std::vector<BvhTriangle> withDegenerates(int count, std::uint32_t seed);

/// Random rays about the triangles' box: half in random directions, half aimed at random points
/// of random triangles (so most of those hit), some with a finite tMax or a tMin above zero.
std::vector<BvhRay> randomRays(std::span<const BvhTriangle> triangles, std::size_t count, std::uint32_t seed);

/// intersectBruteForce for every ray, on all hardware threads.
std::vector<BvhHit> bruteForceHits(std::span<const BvhTriangle> triangles, std::span<const BvhRay> rays);

} // namespace lucent::bvhtest
