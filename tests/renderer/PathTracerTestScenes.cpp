#include "PathTracerTestScenes.h"

#include "bvh/SceneBvh.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <cmath>

namespace lucent::pttest {

shared::GpuMaterial plainMaterial(glm::vec3 baseColor, float metallic, float roughness)
{
    shared::GpuMaterial m{};
    m.baseColorFactor = glm::vec4(baseColor, 1.0f);
    m.metallic = metallic;
    m.roughness = roughness;
    m.normalScale = 1.0f;
    m.occlusionStrength = 1.0f;
    m.baseColorTexture = m.metallicRoughnessTexture = m.normalTexture = m.occlusionTexture = m.emissiveTexture = -1;
    m.alphaCutoff = 0.5f;
    m.specularIor = glm::vec4(1.0f, 1.0f, 1.0f, 1.5f);
    m.specularWeight = 1.0f;
    for (int i = 0; i < TEXTURE_SLOT_COUNT; ++i) {
        m.uvTransform[i * 2] = glm::vec4(1, 0, 0, 0);
        m.uvTransform[i * 2 + 1] = glm::vec4(0, 1, 0, 0);
    }
    return m;
}

shared::GpuMaterial lambert(glm::vec3 albedo)
{
    shared::GpuMaterial m = plainMaterial(albedo, 0.0f, 1.0f);
    m.specularIor = glm::vec4(0.0f, 0.0f, 0.0f, 1.5f);
    m.specularWeight = 0.0f;
    return m;
}

namespace {
void addMesh(RenderScene& scene, std::uint32_t firstVertex, std::uint32_t firstIndex, int material, glm::vec3 lo, glm::vec3 hi)
{
    RenderPrimitive p;
    p.firstIndex = firstIndex;
    p.indexCount = std::uint32_t(scene.indices.size()) - firstIndex;
    p.baseVertex = 0;
    p.material = material;
    p.boundsMin = lo;
    p.boundsMax = hi;
    (void)firstVertex;
    scene.primitives.push_back(p);
    scene.meshes.push_back({std::uint32_t(scene.primitives.size() - 1), 1});
    scene.instances.push_back({glm::mat4(1.0f), std::uint32_t(scene.meshes.size() - 1), scene.instances.size() + 1});
}
RenderVertex vertex(glm::vec3 p, glm::vec3 n, glm::vec2 uv)
{
    return RenderVertex{p, n, uv, glm::vec4(0.0f), uv, glm::vec4(1.0f)};
}
} // namespace

void addSphere(RenderScene& scene, glm::vec3 center, float radius, int material, int rings, int segments)
{
    std::uint32_t first = std::uint32_t(scene.vertices.size());
    std::uint32_t firstIndex = std::uint32_t(scene.indices.size());
    for (int r = 0; r <= rings; ++r) {
        float theta = float(M_PI) * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            float phi = 2.0f * float(M_PI) * float(s) / float(segments);
            glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            scene.vertices.push_back(vertex(center + radius * n, n, {float(s) / segments, float(r) / rings}));
        }
    }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            std::uint32_t a = first + r * (segments + 1) + s, b = a + segments + 1;
            // Counter-clockwise seen from outside.
            scene.indices.insert(scene.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    addMesh(scene, first, firstIndex, material, center - glm::vec3(radius), center + glm::vec3(radius));
}

void addQuad(RenderScene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material)
{
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    std::uint32_t first = std::uint32_t(scene.vertices.size());
    std::uint32_t firstIndex = std::uint32_t(scene.indices.size());
    scene.vertices.push_back(vertex(a, n, {0, 0}));
    scene.vertices.push_back(vertex(b, n, {1, 0}));
    scene.vertices.push_back(vertex(c, n, {1, 1}));
    scene.vertices.push_back(vertex(d, n, {0, 1}));
    scene.indices.insert(scene.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    addMesh(scene, first, firstIndex, material, glm::min(glm::min(a, b), glm::min(c, d)), glm::max(glm::max(a, b), glm::max(c, d)));
}

RenderScene emptyScene()
{
    RenderScene s;
    s.skyAmbient = glm::vec3(0.0f);
    s.groundAmbient = glm::vec3(0.0f);
    return s;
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
