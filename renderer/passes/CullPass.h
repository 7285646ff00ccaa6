#pragma once
// Culling on the GPU (shaders/frustum_cull.comp): a draw table with one record per (instance,
// primitive) pair, and per record an indirect draw command whose instanceCount is 0 when the
// primitive is culled. drawScene draws through the commands (DrawFilter::cull).
//
// The table is ordered by draw batch, not by instance: records that share a material and a
// winding (mirrored instances flip it) lie next to each other, so drawScene can draw a whole
// batch with one glMultiDrawElementsIndirect, the only state set between batches being the
// material's textures and face culling. Each command's baseInstance is its instance's row in
// worlds(), which the vertex stage reads its model matrix from (shaders/mesh.vert, uDrawTable).
//
// Two ways to cull:
// - cull(): the frustum only.
// - Hi-Z occlusion culling in two phases, so that nothing appears a frame late:
//   cullFirstPhase() keeps the records in the frustum that were visible at the end of the last
//   frame; the caller draws them (the G-buffer), builds a depth pyramid from that depth
//   (HiZPass), then cullSecondPhase() tests every record in the frustum against the pyramid,
//   remembers which are visible for the next frame, and writes secondPhaseCommands(): the
//   visible ones the first phase did not draw (what the camera's move uncovered). commands()
//   then holds everything visible, for the later passes (the blended surfaces).
//
// Draw counts (GL_ARB_indirect_parameters, core in GL 4.6): every cull also writes each batch's
// draw count, its size where any of its records is visible and 0 where none is, and drawScene
// draws a batch with glMultiDrawElementsIndirectCount. A batch with nothing to draw is then no
// work for the GPU, which otherwise reads each of its instanceCount-0 commands: occlusion
// culling's second phase draws every batch each frame, and a still camera uncovers nothing.
// The commands stay in place (not compacted), so the draw order, and the image, are the same.
#include "GpuScene.h"
#include "gl/Buffer.h"
#include "gl/BufferTexture.h"
#include "gl/Program.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace lucent {

class HiZPass;

class CullPass
{
public:
    /// `drawCountsSupported`: the GL has ARB_indirect_parameters (draw counts start on then).
    explicit CullPass(const std::filesystem::path& shaderRoot, bool drawCountsSupported = false);

    /// Whether drawScene draws through the batches' draw counts (see the header comment); off,
    /// or where unsupported, each batch's commands are drawn as they are (the fallback).
    void setDrawCounts(bool on) { m_drawCounts = on && m_drawCountsSupported; }
    bool drawCounts() const { return m_drawCounts; }
    /// The counts, GL_PARAMETER_BUFFER_ARB's source: batches().size() uints for commands(), then
    /// as many for secondPhaseCommands().
    GLuint drawCountBuffer() const { return m_drawCountBuffer.id(); }
    /// Byte offset of batch `batch`'s count in drawCountBuffer().
    GLintptr drawCountOffset(std::size_t batch, bool secondPhase) const
    {
        return GLintptr(((secondPhase ? m_batches.size() : 0) + batch) * sizeof(std::uint32_t));
    }
    /// The counts read back (a sync: tests), in drawCountBuffer()'s order.
    std::vector<std::uint32_t> readDrawCounts() const;

    /// The (instance, primitive) pairs in the order drawScene lists them: the instances in
    /// order, each one's mesh's primitives in order, leaving out empty index ranges and meshes
    /// that do not exist. Calls fn(record, instance, primitive); slot(record) is where the
    /// record's command lies in commands().
    template <class Fn>
    static void forEachRecord(const RenderScene& scene, Fn&& fn)
    {
        std::uint32_t record = 0;
        for (const RenderInstance& inst : scene.instances) {
            if (inst.mesh >= scene.meshes.size())
                continue;
            const RenderMesh& mesh = scene.meshes[inst.mesh];
            for (std::uint32_t p = mesh.firstPrimitive;
                 p < mesh.firstPrimitive + mesh.primitiveCount && p < scene.primitives.size(); ++p)
                if (scene.primitives[p].indexCount > 0)
                    fn(record++, inst, scene.primitives[p]);
        }
    }

    /// A run of commands drawn with the same state.
    struct Batch
    {
        std::uint32_t firstSlot = 0;
        std::uint32_t count = 0;
        int material = -1;
        bool blended = false;  ///< the material is alpha-blended
        bool mirrored = false; ///< the instances' matrices flip the winding (negative determinant)
        long long triangles = 0; ///< the batch's triangles, culled ones included
    };

    /// Brings the table up to date with `gpu`'s scene (rebuilt only when its geometry or
    /// instances changed: GpuScene::drawGeneration) and writes every record's command for the
    /// frustum of `viewProj`, a visible draw drawn `instances` times. The current program is
    /// kept; storage bindings 0-4 are not. Ends with the barrier indirect draws need.
    void cull(const GpuScene& gpu, const glm::mat4& viewProj, int instances = 1);
    /// Occlusion culling's first phase: the records in the frustum that were visible at the end
    /// of the last frame (none on the first frame or after the table's shape changed).
    void cullFirstPhase(const GpuScene& gpu, const glm::mat4& viewProj);
    /// Its second phase, after the first phase's surfaces were drawn and `hiz` built from their
    /// depth: see the header comment. `viewProj` is the first phase's.
    void cullSecondPhase(const GpuScene& gpu, const glm::mat4& viewProj, const HiZPass& hiz);

    /// Whether the commands were written for `gpu`'s scene as it is now and `instances` (what
    /// drawScene checks before drawing through them).
    bool current(const GpuScene& gpu, int instances) const
    {
        return m_generation == gpu.drawGeneration() && m_generation != 0 && m_instances == instances;
    }
    /// The indirect commands, one GpuDrawCommand per record, in slot order.
    GLuint commands() const { return m_commands.id(); }
    /// The second phase's commands (occlusion culling), in the same slots.
    GLuint secondPhaseCommands() const { return m_secondCommands.id(); }
    static constexpr std::size_t kCommandBytes = 20;
    int recordCount() const { return m_recordCount; }
    /// Where record `record` (forEachRecord's numbering) lies in the command buffers.
    std::uint32_t slot(std::uint32_t record) const { return m_slotOfRecord[record]; }
    const std::vector<Batch>& batches() const { return m_batches; }
    /// Every instance's world matrix, by instance index (what baseInstance names), as four
    /// RGBA32F texels a matrix (the vertex stage's view of it).
    const gl::BufferTexture& worlds() const { return m_worldsTexture; }
    /// 0, 1, 2, ...: the instanced vertex attribute that hands baseInstance to the vertex stage
    /// (GLSL 4.50 has no gl_BaseInstance), one entry per instance.
    const gl::Buffer& drawIds() const { return m_drawIds; }
    /// Records the last cull left visible (after cullSecondPhase: visible in either phase).
    /// Reads the GPU counter back (a sync): for tests and statistics, not every frame.
    int visibleCount() const;
    /// Records the last cullSecondPhase() found visible that the first phase had not drawn.
    int secondPhaseCount() const;
    /// How often the table was rebuilt (tests: it is not rebuilt when nothing changed).
    int rebuilds() const { return m_rebuilds; }
    /// Bytes of the draw table, the instances' matrices, the commands and the counter.
    std::size_t gpuBytes() const
    {
        return m_records.capacity() + m_worlds.capacity() + m_commands.capacity() + m_visible.capacity() +
               m_drawIds.capacity() + m_secondCommands.capacity() + m_lastVisible.capacity() + m_batchSizes.capacity() +
               m_drawCountBuffer.capacity();
    }

private:
    void bringUpToDate(const GpuScene& gpu);
    void rebuild(const RenderScene& scene);
    void dispatch(const gl::Program& program, const glm::mat4& viewProj, int instances);

    gl::Program m_frustum, m_firstPhase, m_secondPhase;
    gl::Buffer m_records, m_worlds, m_commands, m_visible, m_drawIds;
    gl::BufferTexture m_worldsTexture;
    gl::Buffer m_secondCommands, m_lastVisible; // allocated by the first occlusion cull
    gl::Buffer m_batchSizes, m_drawCountBuffer; // a uint per batch; two per batch
    std::vector<std::uint32_t> m_slotOfRecord;
    std::vector<Batch> m_batches;
    std::uint64_t m_generation = 0;
    int m_recordCount = 0;
    int m_instances = 0;
    int m_rebuilds = 0;
    bool m_lastVisibleKnown = false; // m_lastVisible holds a frame's answer for this table's shape
    bool m_drawCountsSupported = false;
    bool m_drawCounts = false;
};

} // namespace lucent
