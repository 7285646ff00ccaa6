#include "SceneTracePass.h"

#include "BvhTracePass.h"

#include "gl/Buffer.h"

namespace lucent {

namespace {
constexpr int kGroupSize = 64; // local_size_x in scene_trace.comp

struct TraceHit
{
    float t, u, v;
    std::uint32_t triangle, instance, pad[3];
};
static_assert(sizeof(TraceHit) == 32);
} // namespace

SceneTracePass::SceneTracePass(const std::filesystem::path& shaderRoot)
    : m_program(gl::Program::compute(shaderRoot, "scene_trace.comp"))
{
}

std::vector<GpuSceneHit> SceneTracePass::trace(const GpuSceneBvh& bvh, std::span<const BvhRay> rays, bool anyHit) const
{
    std::vector<GpuSceneHit> out(rays.size());
    if (rays.empty())
        return out;
    gl::Buffer rayBuffer, hitBuffer;
    rayBuffer.upload(packTraceRays(rays));
    hitBuffer.upload(std::vector<TraceHit>(rays.size()));
    bvh.bind(0);
    rayBuffer.bindBase(GL_SHADER_STORAGE_BUFFER, 4);
    hitBuffer.bindBase(GL_SHADER_STORAGE_BUFFER, 5);
    m_program.set("rayCount", int(rays.size()));
    m_program.set("anyHit", anyHit ? 1 : 0);
    m_program.use();
    glDispatchCompute(GLuint((rays.size() + kGroupSize - 1) / kGroupSize), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<TraceHit> hits(rays.size());
    glGetNamedBufferSubData(hitBuffer.id(), 0, GLsizeiptr(hits.size() * sizeof(TraceHit)), hits.data());
    for (std::size_t i = 0; i < hits.size(); ++i) {
        if (hits[i].instance == 0xffffffffu)
            continue;
        out[i] = {hits[i].t, hits[i].u, hits[i].v, hits[i].triangle, hits[i].instance};
    }
    return out;
}

} // namespace lucent
