#include "MemoryReport.h"

namespace lucent {

MemoryReport::MemoryReport()
{
    for (int i = 0; i < kCount; ++i)
        rows[std::size_t(i)].subsystem = MemorySubsystem(i);
}

MemoryReport& MemoryReport::operator+=(const MemoryReport& other)
{
    for (int i = 0; i < kCount; ++i) {
        rows[std::size_t(i)].cpuBytes += other.rows[std::size_t(i)].cpuBytes;
        rows[std::size_t(i)].gpuBytes += other.rows[std::size_t(i)].gpuBytes;
    }
    return *this;
}

std::size_t MemoryReport::cpuTotal() const
{
    std::size_t n = 0;
    for (const MemoryUse& r : rows)
        n += r.cpuBytes;
    return n;
}

std::size_t MemoryReport::gpuTotal() const
{
    std::size_t n = 0;
    for (const MemoryUse& r : rows)
        n += r.gpuBytes;
    return n;
}

const char* MemoryReport::key(MemorySubsystem s)
{
    switch (s) {
    case MemorySubsystem::Geometry: return "geometry";
    case MemorySubsystem::Bvh: return "bvh";
    case MemorySubsystem::Textures: return "textures";
    case MemorySubsystem::VoxelGrid: return "voxel_grid";
    case MemorySubsystem::RenderTargets: return "render_targets";
    case MemorySubsystem::Shadows: return "shadows";
    case MemorySubsystem::PathTrace: return "path_trace";
    case MemorySubsystem::Other:
    case MemorySubsystem::Count: break;
    }
    return "other";
}

const char* MemoryReport::label(MemorySubsystem s)
{
    switch (s) {
    case MemorySubsystem::Geometry: return "Geometry";
    case MemorySubsystem::Bvh: return "BVH";
    case MemorySubsystem::Textures: return "Textures";
    case MemorySubsystem::VoxelGrid: return "Voxel grid";
    case MemorySubsystem::RenderTargets: return "G-buffer and targets";
    case MemorySubsystem::Shadows: return "Shadow maps";
    case MemorySubsystem::PathTrace: return "Path tracing";
    case MemorySubsystem::Other:
    case MemorySubsystem::Count: break;
    }
    return "Other";
}

} // namespace lucent
