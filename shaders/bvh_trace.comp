#version 450
// Traces a batch of rays through one BVH (renderer/passes/BvhTracePass): one invocation per ray,
// closest or any hit. The wavefront path tracer's intersect stage runs this kernel.
#include "shared/BvhNode.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer BvhNodes { GpuBvhNode bvhNodes[]; };
layout(std430, binding = 1) readonly buffer BvhRefs { uint bvhTriangleRefs[]; };
layout(std430, binding = 2) readonly buffer BvhTriangles { float bvhTriangles[]; };
// Per ray: origin.xyz, tMin, direction.xyz, tMax.
layout(std430, binding = 3) readonly buffer Rays { vec4 rays[]; };
// Per ray: t, u, v and the triangle (0xffffffff: no hit).
struct TraceHit
{
    float t, u, v;
    uint triangle;
};
layout(std430, binding = 4) writeonly buffer Hits { TraceHit hits[]; };

uniform int rayCount;
uniform int anyHit;

#include "bvh_traversal.glsl"

void main()
{
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(rayCount))
        return;
    vec4 a = rays[2u * i], b = rays[2u * i + 1u];
    BvhHitInfo h = bvhTrace(a.xyz, b.xyz, a.w, b.w, anyHit != 0);
    hits[i] = TraceHit(h.t, h.u, h.v, h.triangle);
}
