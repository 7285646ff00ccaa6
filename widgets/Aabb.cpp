#include "Aabb.h"

namespace lucent {

void Aabb::extend(const glm::vec3& p)
{
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
}

namespace {
void extendByInstance(Aabb& box, const RenderScene& scene, const RenderInstance& inst)
{
    const RenderMesh& mesh = scene.meshes[inst.mesh];
    for (std::uint32_t p = mesh.firstPrimitive; p < mesh.firstPrimitive + mesh.primitiveCount;
         ++p) {
        const RenderPrimitive& prim = scene.primitives[p];
        if (prim.boundsMin.x > prim.boundsMax.x)
            continue;
        for (int c = 0; c < 8; ++c) {
            glm::vec3 corner((c & 1) ? prim.boundsMax.x : prim.boundsMin.x,
                             (c & 2) ? prim.boundsMax.y : prim.boundsMin.y,
                             (c & 4) ? prim.boundsMax.z : prim.boundsMin.z);
            box.extend(glm::vec3(inst.world * glm::vec4(corner, 1.0f)));
        }
    }
}
} // namespace

Aabb Aabb::ofNodes(const RenderScene& scene, const std::unordered_set<std::uint64_t>& nodes)
{
    Aabb box;
    for (const RenderInstance& inst : scene.instances)
        if (inst.mesh < scene.meshes.size() && nodes.count(inst.node))
            extendByInstance(box, scene, inst);
    return box;
}

Aabb Aabb::ofScene(const RenderScene& scene)
{
    Aabb box;
    for (const RenderInstance& inst : scene.instances)
        if (inst.mesh < scene.meshes.size())
            extendByInstance(box, scene, inst);
    return box;
}

} // namespace lucent
