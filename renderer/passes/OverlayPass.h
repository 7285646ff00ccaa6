#pragma once
// Lines drawn over the final image (gizmo handles, bounds) and the selection wireframe.
#include "GpuScene.h"
#include "gl/Buffer.h"
#include "gl/Program.h"

#include <filesystem>
#include <vector>

namespace lucent {

struct OverlayVertex
{
    glm::vec3 position;
    glm::vec4 color;
};

class OverlayPass
{
public:
    explicit OverlayPass(const std::filesystem::path& shaderRoot);
    /// Wireframe of one node's instances, depth-tested against depthSource when given.
    void drawSelection(const GpuScene& gpu, std::uint64_t node, const glm::mat4& viewProj, glm::vec4 color);
    /// Pairs of vertices, one line each, no depth test.
    void drawLines(const std::vector<OverlayVertex>& lines, const glm::mat4& viewProj);
    std::size_t gpuBytes() const { return m_lineBuffer.capacity(); }

private:
    gl::Program m_highlight, m_lines;
    gl::Buffer m_lineBuffer;
    gl::GlHandle<gl::deleteVertexArray> m_lineVao;
};

} // namespace lucent
