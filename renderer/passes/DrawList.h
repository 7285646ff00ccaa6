#pragma once
// Walks a GpuScene's instances and issues one draw per primitive; shared by the passes that
// rasterize the scene (shadow, forward, highlight).
#include "GpuScene.h"
#include "gl/Program.h"

#include <functional>

namespace lucent {

struct DrawFilter
{
    bool opaque = true;  ///< opaque and alpha-masked primitives
    bool blended = true; ///< alpha-blended primitives
    std::uint64_t onlyNode = 0; ///< non-zero: only that node's instances
    bool bindTextures = true;
    bool cullBackFaces = true; ///< false: every face drawn (voxelization), whatever the material says
    int instances = 1;         ///< each primitive drawn this many times (gl_InstanceID: layered cube faces)
};

/// Returns the number of draw calls made; adds drawn triangles to *triangles.
int drawScene(const GpuScene& gpu, const gl::Program& program, const DrawFilter& filter,
              long long* triangles = nullptr, const glm::vec3* sortFrom = nullptr);

} // namespace lucent
