#include "BvhInspection.h"

#include "bvh/BvhRefit.h"
#include "pathtrace/CpuPathTracer.h"

#include <algorithm>
#include <cfloat>
#include <chrono>

namespace lucent {

namespace {

/// The settings of the heat's one pass: direct light only (the heat counts the camera rays'
/// queries; bounces would only cost time), a box filter (each ray through its pixel).
PathTraceSettings heatSettings()
{
    PathTraceSettings s;
    s.traversalHeat = true;
    s.maxBounces = 0;
    s.filter = PixelFilter::Box;
    return s;
}

/// Depth of each node reachable from the root, by an explicit stack (trees may be 64 deep).
std::vector<std::uint8_t> nodeDepths(const Bvh& bvh)
{
    std::vector<std::uint8_t> depth(bvh.nodes.size(), BvhInspection::kNotReached);
    if (bvhIsEmpty(bvh))
        return depth;
    std::vector<std::uint32_t> stack{0u};
    depth[0] = 0;
    while (!stack.empty()) {
        const std::uint32_t i = stack.back();
        stack.pop_back();
        const shared::GpuBvhNode& node = bvh.nodes[i];
        const std::uint32_t c = node.firstChildOrTriangle;
        if (node.triangleCount > 0 || c < 1 || std::size_t(c) + 1 >= bvh.nodes.size())
            continue;
        for (std::uint32_t child : {c, c + 1})
            if (depth[child] == BvhInspection::kNotReached) { // a malformed tree is not walked twice
                depth[child] = std::uint8_t(std::min<int>(depth[i] + 1, BvhInspection::kNotReached - 1));
                stack.push_back(child);
            }
    }
    return depth;
}

double millisecondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

BvhInspection::BvhInspection(RenderScene scene, std::vector<QString> meshNames)
    : m_scene(std::move(scene)), m_bvh(SceneBvhOptions{BvhQuality::High})
{
    const auto start = std::chrono::steady_clock::now();
    const SceneBvhReport report = m_bvh.build(m_scene);
    m_blasDepths.resize(m_bvh.blases().size());
    for (std::uint32_t m = 0; m < m_bvh.blases().size(); ++m) {
        const SceneBlas& blas = m_bvh.blases()[m];
        if (!blas.built)
            continue;
        BvhTreeRow row;
        row.name = m < meshNames.size() ? meshNames[m] : QString::number(m);
        row.mesh = m;
        row.instances = std::size_t(std::count_if(m_scene.instances.begin(), m_scene.instances.end(),
                                                  [&](const RenderInstance& in) { return in.mesh == m; }));
        row.stats = BvhStatistics::compute(blas.bvh, blas.triangles, 1.0f, 1.0f);
        row.buildMilliseconds = blas.buildMilliseconds;
        m_rows.push_back(std::move(row));
        m_blasDepths[m] = nodeDepths(blas.bvh);
    }
    // The TLAS's leaves are instance boxes; each stands in as a degenerate triangle across its
    // box's diagonal (whose box is the instance's), which keeps the SAH exact.
    std::vector<BvhTriangle> boxes;
    for (std::uint32_t instance : m_bvh.tlasInstances()) {
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        m_scene.extendByInstance(m_scene.instances[instance], lo, hi);
        boxes.push_back({lo, hi, lo});
    }
    m_tlas.instances = report.tlasInstances;
    m_tlas.buildMilliseconds = report.tlasMilliseconds;
    if (!boxes.empty())
        m_tlas.stats = BvhStatistics::compute(m_bvh.tlas(), boxes, 1.0f, 1.0f);
    m_tlasDepths = nodeDepths(m_bvh.tlas());
    m_traced = std::make_unique<PathTraceScene>(m_scene, m_bvh, heatSettings());
    m_totalMilliseconds = millisecondsSince(start);
}

const std::vector<std::uint8_t>& BvhInspection::blasDepths(std::uint32_t mesh) const
{
    static const std::vector<std::uint8_t> none;
    return mesh < m_blasDepths.size() ? m_blasDepths[mesh] : none;
}

std::vector<float> BvhInspection::traversalHeat(const RenderCamera& camera, int width, int height) const
{
    CpuPathTracer tracer(*m_traced, camera, std::max(width, 1), std::max(height, 1), heatSettings());
    tracer.renderPass();
    return tracer.film().heatImage();
}

} // namespace lucent
