#pragma once
// Ray queries on the GPU (shaders/bvh_trace.comp over shaders/bvh_traversal.glsl): a batch of
// rays against one BVH, closest or any hit, with the same watertight test and slab rules as the
// CPU traversal. The wavefront path tracer's intersection stage; tests hold it to the CPU.

#include "bvh/Bvh.h"
#include "bvh/BvhTraversal.h"
#include "gl/Buffer.h"
#include "gl/Program.h"

#include <filesystem>
#include <span>
#include <vector>

namespace lucent {

/// One tree on the GPU: its nodes, leaf references and triangles (nine floats each).
struct GpuTraceTree
{
    gl::Buffer nodes, refs, triangles;
};

/// Rays as the trace kernels read them: per ray origin.xyz + tMin, then direction.xyz + tMax.
std::vector<glm::vec4> packTraceRays(std::span<const BvhRay> rays);

class BvhTracePass
{
public:
    explicit BvhTracePass(const std::filesystem::path& shaderRoot);

    static GpuTraceTree upload(const Bvh& bvh, std::span<const BvhTriangle> triangles);

    /// One hit per ray (BvhHit::hit() false where nothing was hit). Rays and hits travel through
    /// buffers made here; the path tracer keeps its own and calls dispatch().
    std::vector<BvhHit> trace(const GpuTraceTree& tree, std::span<const BvhRay> rays, bool anyHit = false) const;

    /// Traces `rayCount` rays from `rays` (per ray: origin, tMin, direction, tMax as two vec4)
    /// into `hits` (per ray: t, u, v, triangle as float, float, float, uint); ends with a
    /// storage barrier.
    void dispatch(const GpuTraceTree& tree, GLuint rays, GLuint hits, int rayCount, bool anyHit) const;

private:
    gl::Program m_program;
};

} // namespace lucent
