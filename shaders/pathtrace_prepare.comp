#version 450
// Wavefront path tracer, between bounces: the next queue's indirect dispatch size from its
// counter, and the queue just consumed emptied to collect the bounce after.
layout(local_size_x = 1) in;

#include "pathtrace_state.glsl"

uniform int consumedHeader; // word offset of the header just consumed (0 or 4)
uniform int nextHeader;     // word offset of the header just filled

void main()
{
    uint n = queues[nextHeader + 3];
    queues[nextHeader] = (n + 63u) / 64u;
    queues[nextHeader + 1] = 1u;
    queues[nextHeader + 2] = 1u;
    queues[consumedHeader] = 0u;
    queues[consumedHeader + 3] = 0u;
}
