#include "DrawList.h"

#include "CullPass.h"

#include <algorithm>
#include <cassert>

namespace lucent {

int drawScene(const GpuScene& gpu, const gl::Program& program, const DrawFilter& filter,
              long long* triangles, const glm::vec3* sortFrom)
{
    const RenderScene& s = gpu.scene();
    struct Item { const RenderInstance* inst; const RenderPrimitive* prim; float key; std::uint32_t record; };
    std::vector<Item> items;
    CullPass::forEachRecord(s, [&](std::uint32_t record, const RenderInstance& inst, const RenderPrimitive& prim) {
        if (filter.onlyNode && inst.node != filter.onlyNode)
            return;
        bool blend = prim.material >= 0 && prim.material < int(s.materials.size()) &&
                     s.materials[prim.material].alphaMode == ALPHA_BLEND;
        if ((blend && !filter.blended) || (!blend && !filter.opaque))
            return;
        float key = 0.0f;
        if (sortFrom) {
            glm::vec3 c = glm::vec3(inst.world * glm::vec4(0.5f * (prim.boundsMin + prim.boundsMax), 1.0f));
            key = -glm::distance(c, *sortFrom); // back to front
        }
        items.push_back({&inst, &prim, key, record});
    });
    if (sortFrom)
        std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.key < b.key; });

    glBindVertexArray(gpu.vertexArray());
    gpu.materials().bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    // Commands culled for another scene or instance count would draw the wrong ranges.
    assert(!filter.cull || filter.cull->current(gpu, filter.instances));
    const bool indirect = filter.cull && filter.cull->current(gpu, filter.instances);
    if (indirect)
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, filter.cull->commands());
    const RenderInstance* lastInst = nullptr;
    int lastMaterial = -2;
    for (const Item& it : items) {
        if (it.inst != lastInst) {
            program.set("uModel", it.inst->world);
            if (filter.previousWorld) {
                // The instance's matrix of the last frame, for the G-buffer's velocity.
                const std::size_t i = std::size_t(it.inst - s.instances.data());
                const bool known = i < filter.previousWorld->size();
                program.set("uHasPrevModel", known ? 1 : 0);
                if (known)
                    program.set("uPrevModel", (*filter.previousWorld)[i]);
            }
            // Mirrored transforms flip the winding; keep back-face culling correct for them.
            glFrontFace(glm::determinant(glm::mat3(it.inst->world)) < 0.0f ? GL_CW : GL_CCW);
            lastInst = it.inst;
        }
        if (it.prim->material != lastMaterial) {
            program.set("uMaterial", std::max(it.prim->material, 0));
            if (filter.bindTextures)
                gpu.bindMaterialTextures(it.prim->material);
            bool doubleSided = it.prim->material >= 0 && it.prim->material < int(s.materials.size()) &&
                               s.materials[it.prim->material].doubleSided;
            if (doubleSided || !filter.cullBackFaces)
                glDisable(GL_CULL_FACE);
            else
                glEnable(GL_CULL_FACE);
            lastMaterial = it.prim->material;
        }
        const void* first = reinterpret_cast<const void*>(std::uintptr_t(it.prim->firstIndex) * 4);
        if (indirect)
            glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                   reinterpret_cast<const void*>(std::uintptr_t(it.record) * CullPass::kCommandBytes));
        else if (filter.instances > 1)
            glDrawElementsInstancedBaseVertex(GL_TRIANGLES, GLsizei(it.prim->indexCount), GL_UNSIGNED_INT, first,
                                              filter.instances, it.prim->baseVertex);
        else
            glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(it.prim->indexCount), GL_UNSIGNED_INT, first, it.prim->baseVertex);
        if (triangles)
            *triangles += it.prim->indexCount / 3;
    }
    if (indirect)
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glFrontFace(GL_CCW);
    return int(items.size());
}

} // namespace lucent
