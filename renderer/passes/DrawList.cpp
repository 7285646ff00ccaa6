#include "DrawList.h"

#include "CullPass.h"

#include <algorithm>
#include <cassert>

namespace lucent {

namespace {

void setFaceCulling(const RenderScene& s, int material, const DrawFilter& filter)
{
    const bool doubleSided = material >= 0 && material < int(s.materials.size()) && s.materials[material].doubleSided;
    if (doubleSided || !filter.cullBackFaces)
        glDisable(GL_CULL_FACE);
    else
        glEnable(GL_CULL_FACE);
}

GLuint commandBuffer(const DrawFilter& filter)
{
    return filter.secondPhase ? filter.cull->secondPhaseCommands() : filter.cull->commands();
}

/// The cull's batches, one glMultiDrawElementsIndirect each.
int drawBatches(const GpuScene& gpu, const gl::Program& program, const DrawFilter& filter, long long* triangles)
{
    const CullPass& cull = *filter.cull;
    const GLuint vao = gpu.vertexArray();
    glBindVertexArray(vao);
    gpu.materials().bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    program.set("uDrawTable", 1);
    // GbufferPass binds last frame's matrices by instance where it has them.
    program.set("uHasPrevModel", filter.previousWorld ? 1 : 0);
    cull.worlds().bind(15);
    glVertexArrayVertexBuffer(vao, GpuScene::kDrawInstanceBinding, cull.drawIds().id(), 0, sizeof(std::uint32_t));
    // Instanced draws (the cube faces) repeat the draw's instance index `instances` times.
    glVertexArrayBindingDivisor(vao, GpuScene::kDrawInstanceBinding, GLuint(filter.instances));
    glEnableVertexArrayAttrib(vao, GpuScene::kDrawInstanceAttribute);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commandBuffer(filter));
    // With draw counts, a batch none of whose records is visible draws nothing on the GPU.
    const bool counted = cull.drawCounts();
    if (counted)
        glBindBuffer(GL_PARAMETER_BUFFER_ARB, cull.drawCountBuffer());
    int calls = 0;
    const std::vector<CullPass::Batch>& batches = cull.batches();
    for (std::size_t bi = 0; bi < batches.size(); ++bi) {
        const CullPass::Batch& b = batches[bi];
        if ((b.blended && !filter.blended) || (!b.blended && !filter.opaque))
            continue;
        program.set("uMaterial", gpu.materialSlot(b.material));
        if (filter.bindTextures)
            gpu.bindMaterialTextures(b.material);
        setFaceCulling(gpu.scene(), b.material, filter);
        glFrontFace(b.mirrored ? GL_CW : GL_CCW);
        const void* first = reinterpret_cast<const void*>(std::uintptr_t(b.firstSlot) * CullPass::kCommandBytes);
        if (counted)
            glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, GL_UNSIGNED_INT, first,
                                                cull.drawCountOffset(bi, filter.secondPhase), GLsizei(b.count), 0);
        else
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, first, GLsizei(b.count), 0);
        ++calls;
        if (triangles)
            *triangles += b.triangles;
    }
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    if (counted)
        glBindBuffer(GL_PARAMETER_BUFFER_ARB, 0);
    glDisableVertexArrayAttrib(vao, GpuScene::kDrawInstanceAttribute);
    program.set("uDrawTable", 0);
    glFrontFace(GL_CCW);
    return calls;
}

} // namespace

int drawScene(const GpuScene& gpu, const gl::Program& program, const DrawFilter& filter,
              long long* triangles, const glm::vec3* sortFrom)
{
    // Commands culled for another scene or instance count would draw the wrong ranges.
    assert(!filter.cull || filter.cull->current(gpu, filter.instances));
    const bool indirect = filter.cull && filter.cull->current(gpu, filter.instances);
    if (indirect && filter.multiDraw && !sortFrom && !filter.onlyNode)
        return drawBatches(gpu, program, filter, triangles);
    program.set("uDrawTable", 0);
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
    if (indirect)
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commandBuffer(filter));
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
            program.set("uMaterial", gpu.materialSlot(it.prim->material));
            if (filter.bindTextures)
                gpu.bindMaterialTextures(it.prim->material);
            setFaceCulling(s, it.prim->material, filter);
            lastMaterial = it.prim->material;
        }
        const void* first = reinterpret_cast<const void*>(std::uintptr_t(it.prim->firstIndex) * 4);
        if (indirect)
            glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                   reinterpret_cast<const void*>(std::uintptr_t(filter.cull->slot(it.record)) * CullPass::kCommandBytes));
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
