#include "CullPass.h"

#include "CullRecord.h"

#include <cmath>
#include <vector>

namespace lucent {

namespace {
constexpr int kGroupSize = 64; // local_size_x in frustum_cull.comp
static_assert(sizeof(shared::GpuCullRecord) == 48);
static_assert(sizeof(shared::GpuDrawCommand) == CullPass::kCommandBytes);

bool usableBox(const RenderPrimitive& p)
{
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(p.boundsMin[a]) || !std::isfinite(p.boundsMax[a]) || p.boundsMin[a] > p.boundsMax[a])
            return false;
    return true;
}
} // namespace

CullPass::CullPass(const std::filesystem::path& shaderRoot)
    : m_program(gl::Program::compute(shaderRoot, "frustum_cull.comp"))
{
    const GLuint zero = 0;
    m_visible.upload(&zero, sizeof(zero));
}

void CullPass::rebuild(const RenderScene& scene)
{
    std::vector<shared::GpuCullRecord> records;
    std::vector<glm::mat4> worlds;
    worlds.reserve(scene.instances.size());
    for (const RenderInstance& inst : scene.instances)
        worlds.push_back(inst.world);
    forEachRecord(scene, [&](std::uint32_t, const RenderInstance& inst, const RenderPrimitive& prim) {
        shared::GpuCullRecord r{};
        r.boundsMin = prim.boundsMin;
        r.boundsMax = prim.boundsMax;
        r.instance = std::uint32_t(&inst - scene.instances.data());
        r.alwaysVisible = usableBox(prim) ? 0u : 1u;
        r.indexCount = prim.indexCount;
        r.firstIndex = prim.firstIndex;
        r.baseVertex = prim.baseVertex;
        records.push_back(r);
    });
    m_recordCount = int(records.size());
    m_records.upload(records);
    m_worlds.upload(worlds);
    m_commands.upload(std::vector<shared::GpuDrawCommand>(records.size()));
    ++m_rebuilds;
}

void CullPass::cull(const GpuScene& gpu, const glm::mat4& viewProj, int instances)
{
    if (m_generation != gpu.drawGeneration()) {
        rebuild(gpu.scene());
        m_generation = gpu.drawGeneration();
    }
    m_instances = instances;
    const GLuint zero = 0;
    glClearNamedBufferSubData(m_visible.id(), GL_R32UI, 0, sizeof(zero), GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    if (m_recordCount == 0)
        return;
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    m_records.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    m_worlds.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    m_commands.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
    m_visible.bindBase(GL_SHADER_STORAGE_BUFFER, 3);
    m_program.set("uViewProj", viewProj);
    m_program.set("uRecordCount", m_recordCount);
    m_program.set("uInstances", instances);
    m_program.use();
    // The cleared counter must be in place before the shader's atomics.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    glDispatchCompute(GLuint((m_recordCount + kGroupSize - 1) / kGroupSize), 1, 1);
    // Indirect draws read the commands; visibleCount() reads the counter back.
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    glUseProgram(GLuint(previous));
}

int CullPass::visibleCount() const
{
    GLuint count = 0;
    glGetNamedBufferSubData(m_visible.id(), 0, sizeof(count), &count);
    return int(count);
}

} // namespace lucent
