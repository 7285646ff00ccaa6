#pragma once
// What the renderer holds, per subsystem, CPU and GPU side, summed from the objects it actually
// allocated (gl::Buffer capacities, gl::Texture storage, std::vector capacities), not estimated
// from the scene: `lucent info --memory` and the editor's Memory Report print it.

#include <array>
#include <cstddef>
#include <vector>

namespace lucent {

enum class MemorySubsystem : int
{
    Geometry,      ///< vertices, indices, primitives, meshes, instances, the draw/cull tables
    Bvh,           ///< the scene BVHs: CPU nodes and references, their GPU buffers
    Textures,      ///< GPU texture storage with mips; CPU: the decoded image pixels
    VoxelGrid,     ///< VXGI's radiance grid, its mips and voxelization's channels
    RenderTargets, ///< the G-buffer, lighting and cone-tracing targets, the display target
    Shadows,       ///< the directional shadow map and the point/spot cube maps
    PathTrace,     ///< path-trace accumulation: the film, the wavefront's path state and queues
    Other,         ///< materials, lights, overlays and the rest
    Count
};

struct MemoryUse
{
    MemorySubsystem subsystem = MemorySubsystem::Other;
    std::size_t cpuBytes = 0;
    std::size_t gpuBytes = 0;
};

struct MemoryReport
{
    static constexpr int kCount = int(MemorySubsystem::Count);

    MemoryReport();
    /// Every subsystem in enum order (zeros included), so tables keep one shape.
    std::array<MemoryUse, kCount> rows;

    void addCpu(MemorySubsystem s, std::size_t bytes) { rows[std::size_t(s)].cpuBytes += bytes; }
    void addGpu(MemorySubsystem s, std::size_t bytes) { rows[std::size_t(s)].gpuBytes += bytes; }
    const MemoryUse& operator[](MemorySubsystem s) const { return rows[std::size_t(s)]; }
    MemoryReport& operator+=(const MemoryReport& other);
    std::size_t cpuTotal() const;
    std::size_t gpuTotal() const;

    /// Stable lower-case key ("geometry", "bvh", "voxel_grid", ...): the JSON field names.
    static const char* key(MemorySubsystem s);
    /// What a table shows ("Geometry", "BVH", "Voxel grid", ...).
    static const char* label(MemorySubsystem s);
};

/// Bytes a vector has allocated (its capacity, not its size).
template <class T, class A>
std::size_t vectorBytes(const std::vector<T, A>& v)
{
    return v.capacity() * sizeof(T);
}

} // namespace lucent
