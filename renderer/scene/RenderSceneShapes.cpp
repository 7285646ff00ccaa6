#include "RenderSceneShapes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

namespace lucent::shapes {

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

shared::GpuMaterial emitter(glm::vec3 radiance)
{
    shared::GpuMaterial m = lambert(glm::vec3(0.0f));
    m.emissive = glm::vec4(radiance, 0.0f);
    m.doubleSided = 1;
    return m;
}

RenderVertex vertex(glm::vec3 position, glm::vec3 normal, glm::vec2 uv)
{
    return RenderVertex{position, normal, uv, glm::vec4(0.0f), uv, glm::vec4(1.0f)};
}

void addTriangles(RenderScene& scene, const std::vector<RenderVertex>& vertices, const std::vector<std::uint32_t>& indices,
                  int material)
{
    const std::uint32_t first = std::uint32_t(scene.vertices.size());
    RenderPrimitive p;
    p.firstIndex = std::uint32_t(scene.indices.size());
    p.indexCount = std::uint32_t(indices.size());
    p.material = material;
    p.boundsMin = glm::vec3(std::numeric_limits<float>::max());
    p.boundsMax = glm::vec3(-std::numeric_limits<float>::max());
    for (const RenderVertex& v : vertices) {
        scene.vertices.push_back(v);
        // A non-finite vertex stays out of the bounds, as RenderSceneBuilder keeps it out.
        if (std::isfinite(v.position.x + v.position.y + v.position.z)) {
            p.boundsMin = glm::min(p.boundsMin, v.position);
            p.boundsMax = glm::max(p.boundsMax, v.position);
        }
    }
    for (std::uint32_t i : indices)
        scene.indices.push_back(first + i);
    scene.primitives.push_back(p);
    scene.meshes.push_back({std::uint32_t(scene.primitives.size() - 1), 1});
    scene.instances.push_back({glm::mat4(1.0f), std::uint32_t(scene.meshes.size() - 1), scene.instances.size() + 1});
}

void addQuad(RenderScene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int material)
{
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    addTriangles(scene, {vertex(a, n, {0, 0}), vertex(b, n, {1, 0}), vertex(c, n, {1, 1}), vertex(d, n, {0, 1})},
                 {0, 1, 2, 0, 2, 3}, material);
}

void addSquare(RenderScene& scene, glm::vec3 centre, glm::vec3 normal, float half, int material)
{
    const glm::vec3 u = glm::normalize(glm::cross(normal, std::abs(normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 v = glm::cross(normal, u);
    addQuad(scene, centre - half * u - half * v, centre + half * u - half * v, centre + half * u + half * v,
            centre - half * u + half * v, material);
}

void addSphere(RenderScene& scene, glm::vec3 center, float radius, int material, int rings, int segments)
{
    std::vector<RenderVertex> vertices;
    std::vector<std::uint32_t> indices;
    for (int r = 0; r <= rings; ++r) {
        const float theta = float(M_PI) * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * float(M_PI) * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            vertices.push_back(vertex(center + radius * n, n, {float(s) / segments, float(r) / rings}));
        }
    }
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const std::uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
            indices.insert(indices.end(), {a, b, a + 1, a + 1, b, b + 1}); // counter-clockwise seen from outside
        }
    addTriangles(scene, vertices, indices, material);
}

void addBox(RenderScene& scene, glm::vec3 lo, glm::vec3 hi, int material, bool facingInwards)
{
    const glm::vec3 centre = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
    for (int axis = 0; axis < 3; ++axis)
        for (float side : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f);
            n[axis] = side;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            glm::vec3 du(0.0f), dv(0.0f);
            du[u] = half[u];
            dv[v] = half[v];
            const glm::vec3 c = centre + n * half[axis];
            // (du x dv) points along +axis: wind so the front faces the wanted way.
            const bool alongPlus = (side > 0.0f) != facingInwards;
            if (alongPlus)
                addQuad(scene, c - du - dv, c + du - dv, c + du + dv, c - du + dv, material);
            else
                addQuad(scene, c - du - dv, c - du + dv, c + du + dv, c + du - dv, material);
        }
}

RenderScene emptyScene()
{
    RenderScene s;
    s.skyAmbient = glm::vec3(0.0f);
    s.groundAmbient = glm::vec3(0.0f);
    return s;
}

shared::GpuLight pointLight(glm::vec3 position, glm::vec3 intensity)
{
    shared::GpuLight l{};
    l.positionType = glm::vec4(position, float(LIGHT_POINT));
    l.directionRange = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
    l.colorIntensity = glm::vec4(intensity, 0.0f);
    l.cone = glm::vec4(-1.0f, 1.0f, 1.0f, 0.0f);
    return l;
}

shared::GpuLight directionalLight(glm::vec3 direction, glm::vec3 irradiance)
{
    shared::GpuLight l{};
    l.positionType = glm::vec4(0.0f, 0.0f, 0.0f, float(LIGHT_DIRECTIONAL));
    l.directionRange = glm::vec4(glm::normalize(direction), 0.0f);
    l.colorIntensity = glm::vec4(irradiance, 0.0f);
    l.cone = glm::vec4(-1.0f, 1.0f, 1.0f, 0.0f);
    return l;
}

RenderCamera lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov)
{
    RenderCamera c;
    c.view = glm::lookAt(eye, target, up);
    c.yfov = yfov;
    c.znear = 0.01f;
    c.zfar = 0.0f;
    return c;
}

} // namespace lucent::shapes
