#include "BvhRefitPass.h"

#include "bvh/BvhRefit.h"

namespace lucent {

namespace {
constexpr int kGroupSize = 64; // local_size_x in bvh_refit.comp
} // namespace

BvhRefitPass::BvhRefitPass(const std::filesystem::path& shaderRoot)
    : m_program(gl::Program::compute(shaderRoot, "bvh_refit.comp"))
{
}

GpuRefitTree BvhRefitPass::upload(const Bvh& bvh, std::span<const glm::uvec3> triangleVertices)
{
    GpuRefitTree tree;
    std::vector<std::uint32_t> leaves;
    if (!bvhIsEmpty(bvh))
        for (std::size_t i = 0; i < bvh.nodes.size(); ++i)
            if (i != 1 && bvh.nodes[i].triangleCount > 0)
                leaves.push_back(std::uint32_t(i));
    std::vector<std::uint32_t> parents = bvhParents(bvh);
    tree.nodeCount = int(bvh.nodes.size());
    tree.leafCount = int(leaves.size());
    tree.nodes.upload(bvh.nodes.data(), bvh.nodes.size() * sizeof(shared::GpuBvhNode));
    tree.parents.upload(parents);
    tree.leaves.upload(leaves);
    tree.arrivals.upload(std::vector<std::uint32_t>(bvh.nodes.size(), 0u));
    tree.triangleRefs.upload(bvh.triangleRefs);
    tree.triangleVertices.upload(triangleVertices.data(), triangleVertices.size_bytes());
    return tree;
}

void BvhRefitPass::refit(GpuRefitTree& tree, GLuint vertexBuffer, int vertexCount, int strideFloats,
                         int positionOffsetFloats) const
{
    if (tree.leafCount == 0)
        return;
    const GLuint zero = 0;
    glClearNamedBufferSubData(tree.arrivals.id(), GL_R32UI, 0, GLsizeiptr(tree.nodeCount * sizeof(GLuint)),
                              GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    tree.nodes.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    tree.parents.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    tree.leaves.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
    tree.arrivals.bindBase(GL_SHADER_STORAGE_BUFFER, 3);
    tree.triangleRefs.bindBase(GL_SHADER_STORAGE_BUFFER, 4);
    tree.triangleVertices.bindBase(GL_SHADER_STORAGE_BUFFER, 5);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, vertexBuffer);
    m_program.set("leafCount", tree.leafCount);
    m_program.set("vertexCount", vertexCount);
    m_program.set("vertexStride", strideFloats);
    m_program.set("positionOffset", positionOffsetFloats);
    m_program.use();
    // The cleared counters must be in place before the shader's atomics.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
    glDispatchCompute(GLuint((tree.leafCount + kGroupSize - 1) / kGroupSize), 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

std::vector<shared::GpuBvhNode> BvhRefitPass::download(const GpuRefitTree& tree)
{
    std::vector<shared::GpuBvhNode> nodes(std::size_t(tree.nodeCount));
    glGetNamedBufferSubData(tree.nodes.id(), 0, GLsizeiptr(nodes.size() * sizeof(shared::GpuBvhNode)), nodes.data());
    return nodes;
}

} // namespace lucent
