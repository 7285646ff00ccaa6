#include "VolumeTestScenes.h"

#include "PathTracerTestScenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace lucent::pttest {

glm::vec3 attenuationCoefficient(glm::vec3 color, float distance)
{
    return -glm::log(color) / distance;
}

shared::GpuMaterial transmissive(float ior, float roughness, bool volume, glm::vec3 sigma)
{
    shared::GpuMaterial m = plainMaterial(glm::vec3(1.0f), 0.0f, roughness);
    m.transmission = 1.0f;
    m.specularIor.w = ior;
    m.volume = glm::vec4(sigma, volume ? 1.0f : 0.0f);
    return m;
}

void addSlab(RenderScene& scene, float zFront, float zBack, int material, float halfSize)
{
    const float h = halfSize;
    addQuad(scene, {-h, -h, zFront}, {h, -h, zFront}, {h, h, zFront}, {-h, h, zFront}, material); // faces +z
    addQuad(scene, {-h, h, zBack}, {h, h, zBack}, {h, -h, zBack}, {-h, -h, zBack}, material);     // faces -z
}

void addBackdrop(RenderScene& scene, float radiance)
{
    shared::GpuMaterial m = lambert(glm::vec3(0.0f));
    m.emissive = glm::vec4(glm::vec3(radiance), 0.0f);
    scene.materials.push_back(m);
    const int material = int(scene.materials.size()) - 1;
    addQuad(scene, {-6, -6, -5}, {6, -6, -5}, {6, 6, -5}, {-6, 6, -5}, material);
}

RenderCamera cameraAlongZ(float ymag)
{
    RenderCamera c;
    c.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    c.orthographic = true;
    c.ymag = ymag;
    return c;
}

} // namespace lucent::pttest
