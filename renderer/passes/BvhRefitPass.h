#pragma once
// The BVH refit as a GL compute pass (shaders/bvh_refit.comp): a tree uploaded once keeps its
// topology on the GPU, and each refit recomputes its boxes from a vertex buffer, bottom-up with
// per-node atomic counters. The boxes equal refitBvh's on the CPU (min and max are exact).

#include "bvh/Bvh.h"
#include "gl/Buffer.h"
#include "gl/Program.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <span>
#include <vector>

namespace lucent {

/// One tree's buffers: the nodes (what traversal reads) and what the refit walks by.
struct GpuRefitTree
{
    gl::Buffer nodes, parents, leaves, arrivals, triangleRefs, triangleVertices;
    int nodeCount = 0, leafCount = 0;
};

class BvhRefitPass
{
public:
    explicit BvhRefitPass(const std::filesystem::path& shaderRoot);

    /// Uploads `bvh` and, per triangle it was built over, the triangle's three indices into the
    /// vertex buffer that refit() reads (SceneBlas::triangleVertices; ~0u marks a missing vertex).
    static GpuRefitTree upload(const Bvh& bvh, std::span<const glm::uvec3> triangleVertices);

    /// Refits `tree` to the positions in `vertexBuffer`: `vertexCount` vertices of
    /// `strideFloats` floats each, the position `positionOffsetFloats` floats into a vertex
    /// (RenderVertex: 18 and 0). Ends with a storage barrier, so later GL commands see the boxes.
    void refit(GpuRefitTree& tree, GLuint vertexBuffer, int vertexCount, int strideFloats,
               int positionOffsetFloats = 0) const;

    /// Reads the nodes back (tests, the debug view).
    static std::vector<shared::GpuBvhNode> download(const GpuRefitTree& tree);

private:
    gl::Program m_program;
};

} // namespace lucent
