// std430 structs of the GPU scene BVH (GpuSceneBvh uploads them, scene_traversal.glsl reads them).
#ifndef LUCENT_GPU_SCENE_TYPES_H
#define LUCENT_GPU_SCENE_TYPES_H
#include "Prelude.h"

SHARED_BEGIN

/// One TLAS entry (an instance with geometry and an invertible matrix), 224 bytes.
struct SceneEntry
{
    mat4 world;     // the instance's world matrix (its linear part moves tangents)
    mat4 toObject;  // inverse world matrix, as SceneBvh computes it (double, then float)
    mat4 toNormal;  // upper 3x3: transpose of toObject's linear part (object to world normals)
    uvec4 offsets;  // x: first node, y: first reference, z: first triangle of the BLAS; w: instance
    uvec4 mesh;     // x: mesh index, y: the BLAS's first row in the per-triangle tables
};

SHARED_END
#endif
