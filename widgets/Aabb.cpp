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
    scene.extendByInstance(inst, box.lo, box.hi);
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
