#pragma once
// A SceneBvh on the GPU for shaders/scene_traversal.glsl: the TLAS and every built BLAS
// concatenated into one node, one reference and one triangle buffer (TLAS first), and per TLAS
// entry its inverse matrix and its BLAS's offsets. Bindings are the caller's choice.

#include "bvh/SceneBvh.h"
#include "gl/Buffer.h"
#include "scene/RenderScene.h"

#include <cstdint>
#include <vector>

namespace lucent {

class GpuSceneBvh
{
public:
    GpuSceneBvh(const RenderScene& scene, const SceneBvh& bvh);

    /// Binds nodes, references, triangles and entries to four consecutive SSBO bindings.
    void bind(GLuint firstBinding) const;
    /// Per mesh: where its BLAS triangles start in the concatenated triangle order (~0u: none).
    const std::vector<std::uint32_t>& meshTriangleBase() const { return m_meshTriangleBase; }
    std::uint32_t triangleCount() const { return m_triangleCount; }
    /// Bytes of its four buffers as allocated.
    std::size_t gpuBytes() const
    {
        return m_nodes.capacity() + m_refs.capacity() + m_triangles.capacity() + m_entries.capacity();
    }
    std::size_t cpuBytes() const { return m_meshTriangleBase.capacity() * sizeof(std::uint32_t); }

private:
    gl::Buffer m_nodes, m_refs, m_triangles, m_entries;
    std::vector<std::uint32_t> m_meshTriangleBase;
    std::uint32_t m_triangleCount = 0;
};

} // namespace lucent
