#version 450
// Ray sorting, second kernel: the bins' counts into their first positions (an exclusive prefix
// sum over SORT_KEY_COUNT bins, one invocation: 512 additions), and the queue's length noted.
layout(local_size_x = 1) in;

#include "pathtrace_state.glsl"
#include "pathtrace_sort.glsl"

void main()
{
    uint sum = 0u;
    for (uint k = 0u; k < SORT_KEY_COUNT; ++k) {
        uint n = queues[SORT_BINS + k];
        queues[SORT_BINS + k] = sum;
        sum += n;
    }
    queues[SORT_COUNT] = sum;
}
