#include "PathTracerTestScenes.h"

#include "bvh/SceneBvh.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"
#include "scene/RenderSceneShapes.h"

#include <cmath>

namespace lucent::pttest {

// The shapes live in the renderer (scene/RenderSceneShapes) for the stability suite too.
shared::GpuMaterial plainMaterial(glm::vec3 baseColor, float metallic, float roughness)
{
    return shapes::plainMaterial(baseColor, metallic, roughness);
}

shared::GpuMaterial lambert(glm::vec3 albedo) { return shapes::lambert(albedo); }

void addSphere(RenderScene& scene, glm::vec3 center, float radius, int material, int rings, int segments)
{
    shapes::addSphere(scene, center, radius, material, rings, segments);
}

void addQuad(RenderScene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material)
{
    shapes::addQuad(scene, a, b, c, d, material);
}

RenderScene emptyScene() { return shapes::emptyScene(); }

RenderScene blendedPanelScene(bool lit)
{
    RenderScene scene = emptyScene();
    shared::GpuMaterial panel = lit ? lambert(glm::vec3(0.5f)) : plainMaterial(glm::vec3(1.0f, 0.0f, 0.0f), 0.0f, 1.0f);
    panel.baseColorFactor.a = 0.3f;
    panel.alphaMode = ALPHA_BLEND;
    panel.unlit = lit ? 0 : 1;
    scene.materials.push_back(panel);
    addQuad(scene, {-2, -2, -1}, {2, -2, -1}, {2, 2, -1}, {-2, 2, -1}, 0);
    if (lit) {
        shared::GpuLight sun{};
        sun.positionType = glm::vec4(0, 0, 0, float(LIGHT_DIRECTIONAL));
        sun.directionRange = glm::vec4(0, 0, -1, 0);
        sun.colorIntensity = glm::vec4(2.0f, 2.0f, 2.0f, 0.0f);
        sun.cone = glm::vec4(-1.0f, 1.0f, 1.0f, 0.0f);
        scene.lights.push_back(sun);
    } else {
        shared::GpuMaterial wall = plainMaterial(glm::vec3(0.0f, 0.0f, 1.0f), 0.0f, 1.0f);
        wall.unlit = 1;
        scene.materials.push_back(wall);
        addQuad(scene, {-4, -4, -2}, {4, -4, -2}, {4, 4, -2}, {-4, 4, -2}, 1);
    }
    return scene;
}

Film render(const RenderScene& scene, const RenderCamera& camera, int width, int height, PathTraceSettings settings, int spp)
{
    SceneBvhOptions options;
    options.quality = BvhQuality::Fast;
    SceneBvh bvh(options);
    bvh.build(scene);
    PathTraceScene pts(scene, bvh, settings);
    CpuPathTracer tracer(pts, camera, width, height, settings);
    for (int i = 0; i < spp; ++i)
        tracer.renderPass();
    return tracer.film();
}

} // namespace lucent::pttest
