#include "RenderScene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <limits>

namespace lucent {

static_assert(sizeof(shared::GpuMaterial) == 288, "GpuMaterial must match std430 layout");
static_assert(offsetof(shared::GpuMaterial, volume) == 272);
static_assert(offsetof(shared::GpuMaterial, metallic) == 32);
static_assert(offsetof(shared::GpuMaterial, doubleSided) == 76);
static_assert(offsetof(shared::GpuMaterial, uvSets) == 80);
static_assert(offsetof(shared::GpuMaterial, uvTransform) == 96);
static_assert(offsetof(shared::GpuMaterial, specularIor) == 256);
static_assert(offsetof(shared::GpuMaterial, specularWeight) == 88);
static_assert(sizeof(shared::GpuLight) == 64, "GpuLight must match std430 layout");
static_assert(offsetof(shared::GpuLight, cone) == 48);

glm::vec3 RenderCamera::position() const { return glm::vec3(glm::inverse(view)[3]); }

glm::mat4 RenderCamera::projection(float aspect) const
{
    if (orthographic) {
        float y = ymag, x = ymag * aspect;
        return glm::ortho(-x, x, -y, y, znear, zfar > znear ? zfar : znear + 1000.0f);
    }
    if (zfar <= 0.0f)
        return glm::infinitePerspective(yfov, aspect, znear);
    return glm::perspective(yfov, aspect, znear, zfar);
}

void RenderScene::extendByInstance(const RenderInstance& inst, glm::vec3& lo, glm::vec3& hi) const
{
    if (inst.mesh >= meshes.size())
        return;
    const RenderMesh& m = meshes[inst.mesh];
    for (std::uint32_t p = m.firstPrimitive; p < m.firstPrimitive + m.primitiveCount; ++p) {
        const RenderPrimitive& prim = primitives[p];
        if (prim.boundsMin.x > prim.boundsMax.x)
            continue;
        for (int c = 0; c < 8; ++c) {
            glm::vec3 corner((c & 1) ? prim.boundsMax.x : prim.boundsMin.x,
                             (c & 2) ? prim.boundsMax.y : prim.boundsMin.y,
                             (c & 4) ? prim.boundsMax.z : prim.boundsMin.z);
            glm::vec3 w = glm::vec3(inst.world * glm::vec4(corner, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
}

void RenderScene::worldBounds(glm::vec3& lo, glm::vec3& hi) const
{
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = -lo;
    for (const RenderInstance& inst : instances)
        extendByInstance(inst, lo, hi);
}

void RenderScene::boundingSphere(glm::vec3& center, float& radius) const
{
    glm::vec3 lo, hi;
    worldBounds(lo, hi);
    if (lo.x > hi.x) {
        center = glm::vec3(0.0f);
        radius = 1.0f;
        return;
    }
    center = 0.5f * (lo + hi);
    radius = std::max(0.5f * glm::length(hi - lo), 1e-3f);
}

std::size_t RenderScene::triangleCount() const
{
    std::size_t n = 0;
    for (const RenderInstance& inst : instances) {
        const RenderMesh& m = meshes[inst.mesh];
        for (std::uint32_t p = m.firstPrimitive; p < m.firstPrimitive + m.primitiveCount; ++p)
            n += primitives[p].indexCount / 3;
    }
    return n;
}

bool RenderScene::emitsLight() const
{
    for (const RenderInstance& inst : instances) {
        if (inst.mesh >= meshes.size())
            continue;
        const RenderMesh& m = meshes[inst.mesh];
        for (std::uint32_t p = m.firstPrimitive; p < m.firstPrimitive + m.primitiveCount && p < primitives.size(); ++p) {
            const int mat = primitives[p].material;
            if (mat >= 0 && mat < int(materials.size()) && primitives[p].indexCount >= 3) {
                const glm::vec4& e = materials[mat].emissive;
                if (e.r > 0.0f || e.g > 0.0f || e.b > 0.0f)
                    return true;
            }
        }
    }
    return false;
}

} // namespace lucent
