#pragma once
// Hand-built RenderScene parts: plain materials, quads, boxes and spheres appended as one mesh,
// primitive and instance each, and cameras looking at a point. For scenes made in code: the
// stability suite's cases (renderer/stability) and the renderer's tests.

#include "scene/RenderScene.h"

#include <glm/glm.hpp>

namespace lucent::shapes {

/// A material with no textures and identity texture transforms.
shared::GpuMaterial plainMaterial(glm::vec3 baseColor, float metallic, float roughness);
/// Pure Lambert: KHR_materials_specular factor 0 removes the specular layer.
shared::GpuMaterial lambert(glm::vec3 albedo);
/// A black, double-sided surface that emits `radiance` (an area light to every method).
shared::GpuMaterial emitter(glm::vec3 radiance);

/// Appends the quad a, b, c, d (counter-clockwise seen from the front) with normal n.
void addQuad(RenderScene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material);
/// A square of half-size `half` centred on `centre`, facing `normal` (any unit vector).
void addSquare(RenderScene& scene, glm::vec3 centre, glm::vec3 normal, float half, int material);
/// Appends a UV sphere (smooth normals, outward winding) as one mesh, primitive and instance.
void addSphere(RenderScene& scene, glm::vec3 center, float radius, int material, int rings = 64, int segments = 128);
/// The six faces of the box lo..hi facing inwards (a room seen from inside) or outwards.
void addBox(RenderScene& scene, glm::vec3 lo, glm::vec3 hi, int material, bool facingInwards);
/// Appends the triangles `indices` over `vertices` (positions and normals as given) as one mesh.
void addTriangles(RenderScene& scene, const std::vector<RenderVertex>& vertices, const std::vector<std::uint32_t>& indices,
                  int material);
RenderVertex vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 uv = glm::vec2(0.0f));

/// An empty scene: no lights, no environment.
RenderScene emptyScene();
/// A point light of `intensity` (radiant intensity per colour channel) that casts shadows.
shared::GpuLight pointLight(glm::vec3 position, glm::vec3 intensity);
/// A sun: light travelling along `direction`, `irradiance` per colour channel, casting shadows.
shared::GpuLight directionalLight(glm::vec3 direction, glm::vec3 irradiance);
/// A perspective camera at `eye` looking at `target`.
RenderCamera lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov = 0.8f);

} // namespace lucent::shapes
