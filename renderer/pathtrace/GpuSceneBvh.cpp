#include "GpuSceneBvh.h"

#include "GpuSceneTypes.h"

static_assert(sizeof(lucent::shared::SceneEntry) == 224);

namespace lucent {

GpuSceneBvh::GpuSceneBvh(const RenderScene& scene, const SceneBvh& bvh)
{
    std::vector<shared::GpuBvhNode> nodes(bvh.tlas().nodes.begin(), bvh.tlas().nodes.end());
    std::vector<std::uint32_t> refs = bvh.tlas().triangleRefs;
    std::vector<BvhTriangle> triangles;
    struct Offsets
    {
        std::uint32_t node, ref, triangle;
    };
    std::vector<Offsets> blasAt(bvh.blases().size(), Offsets{~0u, ~0u, ~0u});
    m_meshTriangleBase.assign(bvh.blases().size(), ~0u);
    for (std::size_t m = 0; m < bvh.blases().size(); ++m) {
        const SceneBlas& b = bvh.blases()[m];
        if (!b.built)
            continue;
        blasAt[m] = {std::uint32_t(nodes.size()), std::uint32_t(refs.size()), std::uint32_t(triangles.size())};
        m_meshTriangleBase[m] = std::uint32_t(triangles.size());
        nodes.insert(nodes.end(), b.bvh.nodes.begin(), b.bvh.nodes.end());
        refs.insert(refs.end(), b.bvh.triangleRefs.begin(), b.bvh.triangleRefs.end());
        triangles.insert(triangles.end(), b.triangles.begin(), b.triangles.end());
    }
    m_triangleCount = std::uint32_t(triangles.size());

    // The entries in TLAS order, with the matrices SceneBvh computes (inverse in double, then float).
    std::vector<shared::SceneEntry> entries;
    for (std::uint32_t instance : bvh.tlasInstances()) {
        const RenderInstance& inst = scene.instances[instance];
        const glm::mat4 toObject(glm::inverse(glm::dmat4(inst.world)));
        shared::SceneEntry e;
        e.world = inst.world;
        e.toObject = toObject;
        e.toNormal = glm::mat4(glm::transpose(glm::mat3(toObject)));
        const Offsets& o = blasAt[inst.mesh];
        e.offsets = glm::uvec4(o.node, o.ref, o.triangle, instance);
        e.mesh = glm::uvec4(inst.mesh, o.triangle, 0u, 0u);
        entries.push_back(e);
    }
    // Empty buffers cannot be bound: one unused element keeps the bindings valid.
    if (refs.empty())
        refs.push_back(0);
    if (triangles.empty())
        triangles.push_back({});
    if (entries.empty())
        entries.push_back({});
    m_nodes.upload(nodes);
    m_refs.upload(refs);
    m_triangles.upload(triangles);
    m_entries.upload(entries);
}

void GpuSceneBvh::bind(GLuint firstBinding) const
{
    m_nodes.bindBase(GL_SHADER_STORAGE_BUFFER, firstBinding);
    m_refs.bindBase(GL_SHADER_STORAGE_BUFFER, firstBinding + 1);
    m_triangles.bindBase(GL_SHADER_STORAGE_BUFFER, firstBinding + 2);
    m_entries.bindBase(GL_SHADER_STORAGE_BUFFER, firstBinding + 3);
}

} // namespace lucent
