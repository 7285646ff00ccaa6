#include "CullPass.h"

#include "CullRecord.h"
#include "HiZPass.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>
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

CullPass::CullPass(const std::filesystem::path& shaderRoot, bool drawCountsSupported)
    : m_frustum(gl::Program::compute(shaderRoot, "frustum_cull.comp")),
      m_firstPhase(gl::Program::compute(shaderRoot, "frustum_cull.comp", "#define FIRST_PHASE 1")),
      m_secondPhase(gl::Program::compute(shaderRoot, "frustum_cull.comp", "#define SECOND_PHASE 1")),
      m_drawCountsSupported(drawCountsSupported), m_drawCounts(drawCountsSupported)
{
    const GLuint zero[2] = {0, 0};
    m_visible.upload(zero, sizeof(zero));
}

void CullPass::rebuild(const RenderScene& scene)
{
    struct Entry { shared::GpuCullRecord record; int material; bool blended, mirrored; };
    std::vector<Entry> entries;
    forEachRecord(scene, [&](std::uint32_t, const RenderInstance& inst, const RenderPrimitive& prim) {
        shared::GpuCullRecord r{};
        r.boundsMin = prim.boundsMin;
        r.boundsMax = prim.boundsMax;
        r.instance = std::uint32_t(&inst - scene.instances.data());
        r.alwaysVisible = usableBox(prim) ? 0u : 1u;
        r.indexCount = prim.indexCount;
        r.firstIndex = prim.firstIndex;
        r.baseVertex = prim.baseVertex;
        const int m = prim.material >= 0 && prim.material < int(scene.materials.size()) ? prim.material : -1;
        const bool blended = m >= 0 && scene.materials[m].alphaMode == ALPHA_BLEND;
        entries.push_back({r, m, blended, glm::determinant(glm::mat3(inst.world)) < 0.0f});
    });
    // Batches: by blending, material and winding; within one, the records keep their order.
    std::vector<std::uint32_t> order(entries.size());
    std::iota(order.begin(), order.end(), 0u);
    auto key = [&](std::uint32_t i) { return std::make_tuple(entries[i].blended, entries[i].material, entries[i].mirrored); };
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });

    std::vector<std::uint32_t> slotOfRecord(entries.size());
    std::vector<shared::GpuCullRecord> records;
    records.reserve(entries.size());
    m_batches.clear();
    for (std::uint32_t slot = 0; slot < order.size(); ++slot) {
        const Entry& e = entries[order[slot]];
        slotOfRecord[order[slot]] = slot;
        records.push_back(e.record);
        if (m_batches.empty() || key(order[slot]) != key(order[slot - 1]))
            m_batches.push_back({slot, 0, e.material, e.blended, e.mirrored, 0});
        ++m_batches.back().count;
        m_batches.back().triangles += e.record.indexCount / 3;
        records.back().batch = std::uint32_t(m_batches.size() - 1);
    }
    std::vector<std::uint32_t> batchSizes;
    for (const Batch& b : m_batches)
        batchSizes.push_back(b.count);
    if (batchSizes.empty())
        batchSizes.push_back(0); // no zero-sized buffers
    m_batchSizes.upload(batchSizes);
    m_drawCountBuffer.upload(std::vector<std::uint32_t>(2 * batchSizes.size(), 0u));
    // The last frame's visibility carries over while the slots mean the same records: an
    // animation moves instances every frame without reordering anything.
    m_lastVisibleKnown = m_lastVisibleKnown && slotOfRecord == m_slotOfRecord;
    m_slotOfRecord = std::move(slotOfRecord);

    std::vector<glm::mat4> worlds;
    std::vector<std::uint32_t> ids(std::max<std::size_t>(scene.instances.size(), 1));
    std::iota(ids.begin(), ids.end(), 0u);
    worlds.reserve(scene.instances.size());
    for (const RenderInstance& inst : scene.instances)
        worlds.push_back(inst.world);
    m_recordCount = int(records.size());
    m_records.upload(records);
    m_worlds.upload(worlds.empty() ? std::vector<glm::mat4>(1) : worlds);
    m_worldsTexture.attach(m_worlds);
    m_drawIds.upload(ids);
    m_commands.upload(std::vector<shared::GpuDrawCommand>(records.size()));
    if (m_secondCommands.size() != 0) {
        m_secondCommands.upload(std::vector<shared::GpuDrawCommand>(records.size()));
        if (!m_lastVisibleKnown)
            m_lastVisible.upload(std::vector<std::uint32_t>(std::max(records.size(), std::size_t(1)), 0u));
    }
    ++m_rebuilds;
}

void CullPass::bringUpToDate(const GpuScene& gpu)
{
    if (m_generation != gpu.drawGeneration()) {
        rebuild(gpu.scene());
        m_generation = gpu.drawGeneration();
    }
}

void CullPass::dispatch(const gl::Program& program, const glm::mat4& viewProj, int instances)
{
    m_instances = instances;
    glClearNamedBufferData(m_visible.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    if (m_recordCount == 0)
        return;
    // Set by the records found visible; none found leaves a batch at 0.
    glClearNamedBufferData(m_drawCountBuffer.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    m_records.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    m_worlds.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    m_commands.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
    m_visible.bindBase(GL_SHADER_STORAGE_BUFFER, 3);
    if (m_lastVisible.size() != 0) {
        m_lastVisible.bindBase(GL_SHADER_STORAGE_BUFFER, 4);
        m_secondCommands.bindBase(GL_SHADER_STORAGE_BUFFER, 5);
    }
    program.set("uViewProj", viewProj);
    program.set("uRecordCount", m_recordCount);
    program.set("uInstances", instances);
    program.set("uBatchCount", int(m_batches.size()));
    m_batchSizes.bindBase(GL_SHADER_STORAGE_BUFFER, 6);
    m_drawCountBuffer.bindBase(GL_SHADER_STORAGE_BUFFER, 7);
    program.use();
    // The cleared counter (and the first phase's commands) must be in place before the shader.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
    glDispatchCompute(GLuint((m_recordCount + kGroupSize - 1) / kGroupSize), 1, 1);
    // Indirect draws read the commands; visibleCount() reads the counter back.
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(GLuint(previous));
}

void CullPass::cull(const GpuScene& gpu, const glm::mat4& viewProj, int instances)
{
    bringUpToDate(gpu);
    dispatch(m_frustum, viewProj, instances);
}

void CullPass::cullFirstPhase(const GpuScene& gpu, const glm::mat4& viewProj)
{
    bringUpToDate(gpu);
    if (m_secondCommands.size() == 0 && m_recordCount > 0) {
        // Occlusion culling's buffers exist only once it is used.
        m_secondCommands.upload(std::vector<shared::GpuDrawCommand>(std::size_t(m_recordCount)));
        m_lastVisible.upload(std::vector<std::uint32_t>(std::size_t(m_recordCount), 0u));
        m_lastVisibleKnown = false;
    }
    if (!m_lastVisibleKnown && m_lastVisible.size() != 0)
        glClearNamedBufferData(m_lastVisible.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
    dispatch(m_firstPhase, viewProj, 1);
}

void CullPass::cullSecondPhase(const GpuScene& gpu, const glm::mat4& viewProj, const HiZPass& hiz)
{
    bringUpToDate(gpu);
    hiz.bind(0);
    dispatch(m_secondPhase, viewProj, 1);
    m_lastVisibleKnown = true;
}

int CullPass::visibleCount() const
{
    GLuint count = 0;
    glGetNamedBufferSubData(m_visible.id(), 0, sizeof(count), &count);
    return int(count);
}

std::vector<std::uint32_t> CullPass::readDrawCounts() const
{
    std::vector<std::uint32_t> counts(2 * m_batches.size());
    if (!counts.empty())
        glGetNamedBufferSubData(m_drawCountBuffer.id(), 0, GLsizeiptr(counts.size() * sizeof(std::uint32_t)), counts.data());
    return counts;
}

int CullPass::secondPhaseCount() const
{
    GLuint count = 0;
    glGetNamedBufferSubData(m_visible.id(), sizeof(count), sizeof(count), &count);
    return int(count);
}

} // namespace lucent
