#pragma once
// Hand-built RenderScenes for the path tracer's accuracy tests (no Qt here: kept out of moc).

#include "pathtrace/Film.h"
#include "pathtrace/PathTraceSettings.h"
#include "scene/RenderScene.h"

#include <glm/glm.hpp>

namespace lucent::pttest {

/// A material with no textures and identity texture transforms.
shared::GpuMaterial plainMaterial(glm::vec3 baseColor, float metallic, float roughness);
/// Pure Lambert: KHR_materials_specular factor 0 removes the specular layer.
shared::GpuMaterial lambert(glm::vec3 albedo);

/// Appends a UV sphere (smooth normals, outward winding) as one mesh, primitive and instance.
void addSphere(RenderScene& scene, glm::vec3 center, float radius, int material, int rings = 64, int segments = 128);
/// Appends the quad a, b, c, d (counter-clockwise seen from the front) with normal n.
void addQuad(RenderScene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material);
/// An empty scene: no lights, no environment.
RenderScene emptyScene();

/// A panel of opacity 0.3 (alpha blend) at z = -1 filling the view of a camera at the origin
/// looking down -z with yfov 0.5: unlit red in front of an unlit blue wall at z = -2, or
/// (lit) a Lambert panel of albedo 0.5 under a 2 lux sun shining along -z, with nothing behind.
/// The panel's own share is 0.3 x red, or 0.3 x 0.5 / pi x 2 in every channel.
RenderScene blendedPanelScene(bool lit);

/// Renders `spp` passes of the CPU path tracer.
Film render(const RenderScene& scene, const RenderCamera& camera, int width, int height, PathTraceSettings settings,
            int spp);

} // namespace lucent::pttest
