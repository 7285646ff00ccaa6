#version 450
// Traces a batch of rays through the scene BVH (renderer/passes/SceneTracePass): one invocation
// per ray, closest or any hit. Tests hold the two-level GLSL traversal to SceneBvh with it.
#include "shared/BvhNode.h"
#include "shared/GpuSceneTypes.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer BvhNodes { GpuBvhNode bvhNodes[]; };
layout(std430, binding = 1) readonly buffer BvhRefs { uint bvhTriangleRefs[]; };
layout(std430, binding = 2) readonly buffer BvhTriangles { float bvhTriangles[]; };
layout(std430, binding = 3) readonly buffer SceneEntries { SceneEntry sceneEntries[]; };
// Per ray: origin.xyz, tMin, direction.xyz, tMax.
layout(std430, binding = 4) readonly buffer Rays { vec4 rays[]; };
// Per ray: t, u, v, the mesh triangle and the instance (0xffffffff: no hit).
struct SceneTraceHit
{
    float t, u, v;
    uint triangle, instance, pad0, pad1, pad2;
};
layout(std430, binding = 5) writeonly buffer Hits { SceneTraceHit hits[]; };

uniform int rayCount;
uniform int anyHit;

#include "scene_traversal.glsl"

void main()
{
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(rayCount))
        return;
    vec4 a = rays[2u * i], b = rays[2u * i + 1u];
    SceneHitInfo h = sceneTrace(a.xyz, b.xyz, a.w, b.w, anyHit != 0);
    uint instance = h.entry == BVH_NO_HIT ? BVH_NO_HIT : sceneEntries[h.entry].offsets.w;
    hits[i] = SceneTraceHit(h.t, h.u, h.v, h.triangle, instance, 0u, 0u, 0u);
}
