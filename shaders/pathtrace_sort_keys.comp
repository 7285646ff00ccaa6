#version 450
// Wavefront path tracer, ray sorting (PathTraceSettings::sortRays), first of three kernels: each
// live path's next ray gets a key, the cell of its origin in the scene box (4 x 4 x 4, Morton
// order) under the octant of its direction, and the key's bin counts it. The bounce kernel
// intersects and shades in one, so the hit is not known yet: where a ray starts and where it
// heads is the key that brings rays through the same nodes and onto the same surfaces together.
layout(local_size_x = 64) in;

#include "pathtrace_state.glsl"
#include "pathtrace_sort.glsl"

uniform int header;   // word offset of the queue's header (its count in header + 3)
uniform int queue;    // word offset of the queue
uniform vec3 sceneMin;
uniform vec3 cellsPerUnit; // 4 / the scene box's extent per axis (0 for a flat axis)

void main()
{
    uint slot = gl_GlobalInvocationID.x;
    if (slot >= queues[header + 3])
        return;
    PathState st = paths[queues[queue + slot]];
    uint key = rayKey(st.origin.xyz, st.direction.xyz, sceneMin, cellsPerUnit);
    queues[SORT_KEYS + slot] = key;
    atomicAdd(queues[SORT_BINS + key], 1u);
}
