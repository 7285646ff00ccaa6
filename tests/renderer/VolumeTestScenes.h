#pragma once
// Scenes for KHR_materials_volume in the path tracer (test_path_tracer_volume and
// test_gpu_path_tracer): transmissive materials, slabs and an orthographic camera along -z, so
// rays cross the slabs at normal incidence and the transmitted radiance is known exactly.

#include "scene/RenderScene.h"

#include <glm/glm.hpp>

namespace lucent::pttest {

/// glTF's attenuation coefficient for attenuationColor c at attenuationDistance d: -ln(c) / d.
glm::vec3 attenuationCoefficient(glm::vec3 color, float distance);
/// White, fully transmissive, non-metallic, with the given index of refraction and roughness.
/// With `volume` the surface bounds a medium of coefficient sigma (thickness 1), else it is
/// thin-walled and sigma is stored but must be ignored.
shared::GpuMaterial transmissive(float ior, float roughness, bool volume, glm::vec3 sigma = glm::vec3(0.0f));
/// The slab zBack < z < zFront (x and y within +-halfSize) as two quads with outward front faces.
void addSlab(RenderScene& scene, float zFront, float zBack, int material, float halfSize = 3.0f);
/// An emissive quad of radiance `radiance` at z = -5 facing +z, behind the slabs.
void addBackdrop(RenderScene& scene, float radiance);
/// Orthographic, from z = 5 looking down -z, half-height ymag.
RenderCamera cameraAlongZ(float ymag);

} // namespace lucent::pttest
