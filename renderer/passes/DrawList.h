#pragma once
// Walks a GpuScene's instances and issues one draw per primitive; shared by the passes that
// rasterize the scene (shadow, forward, highlight).
#include "GpuScene.h"
#include "gl/Program.h"

#include <functional>

namespace lucent {

class CullPass;

struct DrawFilter
{
    bool opaque = true;  ///< opaque and alpha-masked primitives
    bool blended = true; ///< alpha-blended primitives
    std::uint64_t onlyNode = 0; ///< non-zero: only that node's instances
    bool bindTextures = true;
    bool cullBackFaces = true; ///< false: every face drawn (voxelization), whatever the material says
    int instances = 1;         ///< each primitive drawn this many times (gl_InstanceID: layered cube faces)
    /// Non-null: each draw goes through its record's indirect command, which the GPU culled
    /// (CullPass::cull for this scene and `instances` first; without that, direct draws).
    const CullPass* cull = nullptr;
    /// With `cull`: the second phase's commands of occlusion culling (what the first phase did
    /// not draw), not the final ones.
    bool secondPhase = false;
    /// With `cull`: each of its batches (one material, one winding) is one
    /// glMultiDrawElementsIndirect, the model matrices read by the vertex stage; false: one
    /// indirect draw per record, the CPU setting each instance's matrix (kept for comparison).
    /// Sorted draws and onlyNode always draw one by one.
    bool multiDraw = true;
    /// Set: each instance's world matrix of the last frame by instance index (uPrevModel; none
    /// past the end: uHasPrevModel = 0), for passes that write velocity.
    const std::vector<glm::mat4>* previousWorld = nullptr;
};

/// Returns the number of draw calls made (a multi-draw counts once); adds drawn triangles to
/// *triangles (submitted ones: those the GPU culls included).
int drawScene(const GpuScene& gpu, const gl::Program& program, const DrawFilter& filter,
              long long* triangles = nullptr, const glm::vec3* sortFrom = nullptr);

} // namespace lucent
