#pragma once
// Ray queries against a whole scene on the GPU (shaders/scene_trace.comp over
// shaders/scene_traversal.glsl): a batch of rays, closest or any hit, answering as
// SceneBvh::intersectClosest does (instance, mesh triangle, t, barycentrics).

#include "bvh/BvhTraversal.h"
#include "gl/Program.h"
#include "pathtrace/GpuSceneBvh.h"

#include <filesystem>
#include <span>
#include <vector>

namespace lucent {

struct GpuSceneHit
{
    float t = INFINITY, u = 0, v = 0;
    std::uint32_t meshTriangle = ~0u;
    std::uint32_t instance = ~0u; ///< ~0u: nothing was hit
    bool hit() const { return instance != ~0u; }
};

class SceneTracePass
{
public:
    explicit SceneTracePass(const std::filesystem::path& shaderRoot);
    std::vector<GpuSceneHit> trace(const GpuSceneBvh& bvh, std::span<const BvhRay> rays, bool anyHit = false) const;

private:
    gl::Program m_program;
};

} // namespace lucent
