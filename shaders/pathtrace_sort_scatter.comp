#version 450
// Ray sorting, last kernel: each path index to its bin's next position in the sorted queue
// (the next bounce's input), its key beside it. Within a bin the order is the atomics'; the
// image does not depend on it, as every path's work is its own.
layout(local_size_x = 64) in;

#include "pathtrace_state.glsl"
#include "pathtrace_sort.glsl"

uniform int header;
uniform int queue;

void main()
{
    uint slot = gl_GlobalInvocationID.x;
    if (slot >= queues[header + 3])
        return;
    uint key = queues[SORT_KEYS + slot];
    uint at = atomicAdd(queues[SORT_BINS + key], 1u);
    queues[SORT_QUEUE + at] = queues[queue + slot];
    queues[SORT_SORTED_KEYS + at] = key;
}
