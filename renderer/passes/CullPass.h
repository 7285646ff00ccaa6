#pragma once
// Frustum culling on the GPU (shaders/frustum_cull.comp): a draw table with one record per
// (instance, primitive) pair, and per record an indirect draw command whose instanceCount is 0
// when the primitive's box lies outside the frustum. drawScene draws through the commands
// (DrawFilter::cull), so the CPU still sets per-instance and per-material state while the GPU
// skips the culled draws.
#include "GpuScene.h"
#include "gl/Buffer.h"
#include "gl/Program.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>

namespace lucent {

class CullPass
{
public:
    explicit CullPass(const std::filesystem::path& shaderRoot);

    /// The draw table's order, shared by CullPass and drawScene so they never disagree: the
    /// instances in order, each one's mesh's primitives in order, leaving out empty index
    /// ranges and meshes that do not exist. Calls fn(record, instance, primitive).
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

    /// Brings the table up to date with `gpu`'s scene (rebuilt only when its geometry or
    /// instances changed: GpuScene::drawGeneration) and writes every record's command for the
    /// frustum of `viewProj`, a visible draw drawn `instances` times. The current program is
    /// kept; storage bindings 0-3 are not. Ends with the barrier indirect draws need.
    void cull(const GpuScene& gpu, const glm::mat4& viewProj, int instances = 1);

    /// Whether the commands were written for `gpu`'s scene as it is now and `instances` (what
    /// drawScene checks before drawing through them).
    bool current(const GpuScene& gpu, int instances) const
    {
        return m_generation == gpu.drawGeneration() && m_generation != 0 && m_instances == instances;
    }
    /// The indirect commands, one GpuDrawCommand per record.
    GLuint commands() const { return m_commands.id(); }
    static constexpr std::size_t kCommandBytes = 20;
    int recordCount() const { return m_recordCount; }
    /// Records the last cull() left visible. Reads the GPU counter back (a sync): for tests and
    /// statistics, not every frame.
    int visibleCount() const;
    /// How often the table was rebuilt (tests: it is not rebuilt when nothing changed).
    int rebuilds() const { return m_rebuilds; }
    /// Bytes of the draw table, the instances' matrices, the commands and the counter.
    std::size_t gpuBytes() const
    {
        return m_records.capacity() + m_worlds.capacity() + m_commands.capacity() + m_visible.capacity();
    }

private:
    void rebuild(const RenderScene& scene);

    gl::Program m_program;
    gl::Buffer m_records, m_worlds, m_commands, m_visible;
    std::uint64_t m_generation = 0;
    int m_recordCount = 0;
    int m_instances = 0;
    int m_rebuilds = 0;
};

} // namespace lucent
