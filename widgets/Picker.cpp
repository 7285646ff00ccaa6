#include "Picker.h"

#include "bvh/SceneBvh.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

/// Slab test; true when the ray enters the box before `tMax`.
bool hitsBox(const glm::vec3& origin, const glm::vec3& invDir, const glm::vec3& lo,
             const glm::vec3& hi, float tMax)
{
    glm::vec3 t0 = (lo - origin) * invDir;
    glm::vec3 t1 = (hi - origin) * invDir;
    glm::vec3 tNear = glm::min(t0, t1), tFar = glm::max(t0, t1);
    float enter = std::max({tNear.x, tNear.y, tNear.z, 0.0f});
    float exit = std::min({tFar.x, tFar.y, tFar.z, tMax});
    return enter <= exit;
}

/// Möller-Trumbore, two-sided; returns t along the (unnormalised) direction or a negative value.
float hitTriangle(const glm::vec3& o, const glm::vec3& d, const glm::vec3& a, const glm::vec3& b,
                  const glm::vec3& c)
{
    glm::vec3 e1 = b - a, e2 = c - a;
    glm::vec3 p = glm::cross(d, e2);
    float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f)
        return -1.0f;
    float inv = 1.0f / det;
    glm::vec3 s = o - a;
    float u = glm::dot(s, p) * inv;
    if (u < 0.0f || u > 1.0f)
        return -1.0f;
    glm::vec3 q = glm::cross(s, e1);
    float v = glm::dot(d, q) * inv;
    if (v < 0.0f || u + v > 1.0f)
        return -1.0f;
    return glm::dot(e2, q) * inv;
}

} // namespace

PickHit Picker::pick(const RenderScene& scene, const Ray& ray)
{
    PickHit best;
    for (const RenderInstance& inst : scene.instances) {
        if (inst.mesh >= scene.meshes.size())
            continue;
        // Intersect in object space: t along the transformed (unnormalised) direction equals t
        // along the world ray, so distances stay comparable across instances.
        glm::mat4 toObject = glm::inverse(inst.world);
        glm::vec3 o = glm::vec3(toObject * glm::vec4(ray.origin, 1.0f));
        glm::vec3 d = glm::vec3(toObject * glm::vec4(ray.direction, 0.0f));
        if (!std::isfinite(o.x) || glm::dot(d, d) == 0.0f)
            continue; // degenerate (zero scale) instance
        // Nudge zero components so the slab test never computes 0 * inf = NaN.
        glm::vec3 safeDir = d;
        for (int k = 0; k < 3; ++k)
            if (std::abs(safeDir[k]) < 1e-20f)
                safeDir[k] = 1e-20f;
        glm::vec3 invDir = 1.0f / safeDir;
        const RenderMesh& mesh = scene.meshes[inst.mesh];
        for (std::uint32_t p = mesh.firstPrimitive; p < mesh.firstPrimitive + mesh.primitiveCount;
             ++p) {
            const RenderPrimitive& prim = scene.primitives[p];
            if (!hitsBox(o, invDir, prim.boundsMin, prim.boundsMax, best.distance))
                continue;
            const std::uint32_t end = std::min<std::uint32_t>(prim.firstIndex + prim.indexCount,
                                                              std::uint32_t(scene.indices.size()));
            for (std::uint32_t i = prim.firstIndex; i + 3 <= end; i += 3) {
                std::int64_t ia = std::int64_t(scene.indices[i]) + prim.baseVertex;
                std::int64_t ib = std::int64_t(scene.indices[i + 1]) + prim.baseVertex;
                std::int64_t ic = std::int64_t(scene.indices[i + 2]) + prim.baseVertex;
                const std::int64_t n = std::int64_t(scene.vertices.size());
                if (ia < 0 || ib < 0 || ic < 0 || ia >= n || ib >= n || ic >= n)
                    continue;
                float t = hitTriangle(o, d, scene.vertices[ia].position,
                                      scene.vertices[ib].position, scene.vertices[ic].position);
                if (t > 0.0f && t < best.distance) {
                    best.distance = t;
                    best.node = inst.node;
                }
            }
        }
    }
    return best;
}

PickHit Picker::pick(const SceneBvh& bvh, const RenderScene& scene, const Ray& ray)
{
    SceneBvhHit hit;
    if (!bvh.intersectClosest(BvhRay{ray.origin, ray.direction, 0.0f, INFINITY}, hit) ||
        hit.instance >= scene.instances.size())
        return {};
    PickHit out;
    out.node = scene.instances[hit.instance].node;
    out.distance = hit.t;
    return out;
}

} // namespace lucent
