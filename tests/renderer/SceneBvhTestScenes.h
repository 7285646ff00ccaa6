#pragma once
// RenderScenes for the scene BVH tests (synthetic, with instancing, mirrored, singular and
// deforming instances) and the references the TLAS is held to: a brute force over every
// instance's triangles in instance space (the same arithmetic as the TLAS query) and one over
// all world-space triangles.

#include "bvh/SceneBvh.h"
#include "scene/RenderScene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lucent::scenebvhtest {

/// Appends a mesh of `triangles` split into `primitives` primitives (materials 0, 1, ...),
/// indexed, with each primitive's vertices after a non-zero base vertex; returns its index.
std::uint32_t addMesh(RenderScene& scene, std::span<const BvhTriangle> triangles, int primitives);

/// Three shared meshes (sphere, soup, plane) instanced many times with rotations, non-uniform
/// and mirroring scales, one unused mesh, one instance with a singular matrix, and a per-node
/// deformed copy (nodeMeshes) of the sphere.
RenderScene syntheticScene(std::uint32_t seed);

/// Moves every vertex of `mesh` by a random offset of up to `amount` (same topology).
void deformMesh(RenderScene& scene, std::uint32_t mesh, float amount, std::uint32_t seed);

/// Every instance's triangles in world space (in SceneBlas order), but for instances with a
/// singular matrix, which SceneBvh leaves out; `owner` gets, per triangle,
/// the instance and the triangle's index within its mesh.
std::vector<BvhTriangle> worldTriangles(const RenderScene& scene, std::vector<glm::uvec2>* owner = nullptr);

/// Random rays about the scene's world triangles (BvhTestMeshes::randomRays).
std::vector<BvhRay> sceneRays(const RenderScene& scene, std::size_t count, std::uint32_t seed);

/// Per instance, the inverse of its world matrix as SceneBvh computes it (in double, then
/// float); a NaN matrix for a singular one.
std::vector<glm::mat4> instanceInverses(const RenderScene& scene);

/// The nearest hit over all instances (in index order, the lowest winning exact ties), each
/// tested by intersectBruteForce on the SceneBvh's BLAS triangles with the ray in instance space.
SceneBvhHit bruteForceInstances(const SceneBvh& bvh, const RenderScene& scene,
                                std::span<const glm::mat4> inverses, const BvhRay& ray);

} // namespace lucent::scenebvhtest
