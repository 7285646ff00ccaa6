#include "BvhTracePass.h"

#include <cstring>

namespace lucent {

namespace {
constexpr int kGroupSize = 64; // local_size_x in bvh_trace.comp

struct TraceHit
{
    float t, u, v;
    std::uint32_t triangle;
};
static_assert(sizeof(TraceHit) == 16);
} // namespace

std::vector<glm::vec4> packTraceRays(std::span<const BvhRay> rays)
{
    std::vector<glm::vec4> packed;
    packed.reserve(rays.size() * 2);
    for (const BvhRay& r : rays) {
        packed.emplace_back(r.origin, r.tMin);
        packed.emplace_back(r.direction, r.tMax);
    }
    return packed;
}

BvhTracePass::BvhTracePass(const std::filesystem::path& shaderRoot)
    : m_program(gl::Program::compute(shaderRoot, "bvh_trace.comp"))
{
}

GpuTraceTree BvhTracePass::upload(const Bvh& bvh, std::span<const BvhTriangle> triangles)
{
    GpuTraceTree tree;
    tree.nodes.upload(bvh.nodes.data(), bvh.nodes.size() * sizeof(shared::GpuBvhNode));
    // An empty buffer cannot be bound: one unused entry keeps the bindings valid.
    const std::uint32_t none = 0;
    if (bvh.triangleRefs.empty())
        tree.refs.upload(&none, sizeof none);
    else
        tree.refs.upload(bvh.triangleRefs);
    const BvhTriangle zero{};
    if (triangles.empty())
        tree.triangles.upload(&zero, sizeof zero);
    else
        tree.triangles.upload(triangles.data(), triangles.size_bytes());
    return tree;
}

void BvhTracePass::dispatch(const GpuTraceTree& tree, GLuint rays, GLuint hits, int rayCount, bool anyHit) const
{
    if (rayCount <= 0)
        return;
    tree.nodes.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    tree.refs.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    tree.triangles.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, rays);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, hits);
    m_program.set("rayCount", rayCount);
    m_program.set("anyHit", anyHit ? 1 : 0);
    m_program.use();
    glDispatchCompute(GLuint((rayCount + kGroupSize - 1) / kGroupSize), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

std::vector<BvhHit> BvhTracePass::trace(const GpuTraceTree& tree, std::span<const BvhRay> rays, bool anyHit) const
{
    std::vector<BvhHit> out(rays.size());
    if (rays.empty())
        return out;
    gl::Buffer rayBuffer, hitBuffer;
    rayBuffer.upload(packTraceRays(rays));
    hitBuffer.upload(std::vector<TraceHit>(rays.size()));
    dispatch(tree, rayBuffer.id(), hitBuffer.id(), int(rays.size()), anyHit);
    std::vector<TraceHit> hits(rays.size());
    glGetNamedBufferSubData(hitBuffer.id(), 0, GLsizeiptr(hits.size() * sizeof(TraceHit)), hits.data());
    for (std::size_t i = 0; i < hits.size(); ++i) {
        if (hits[i].triangle == 0xffffffffu)
            continue;
        out[i].t = hits[i].t;
        out[i].u = hits[i].u;
        out[i].v = hits[i].v;
        out[i].triangle = hits[i].triangle;
    }
    return out;
}

} // namespace lucent
