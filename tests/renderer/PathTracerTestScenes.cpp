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
