// Ray sorting's layout in the Queues buffer (after the two headers and the two queues of
// `pixelCount` entries each, GpuPathTracer) and its key.
#ifndef LUCENT_PATHTRACE_SORT_GLSL
#define LUCENT_PATHTRACE_SORT_GLSL

#define SORT_KEY_COUNT 512u
uniform int pixelCount; // entries a queue holds
#define SORT_QUEUE (QUEUE_HEADER_WORDS + 2u * uint(pixelCount))       // the sorted queue
#define SORT_SORTED_KEYS (QUEUE_HEADER_WORDS + 3u * uint(pixelCount)) // its keys, in its order
#define SORT_KEYS (QUEUE_HEADER_WORDS + 4u * uint(pixelCount))        // the unsorted queue's keys
#define SORT_BINS (QUEUE_HEADER_WORDS + 5u * uint(pixelCount))        // SORT_KEY_COUNT counts, then positions
#define SORT_COUNT (SORT_BINS + SORT_KEY_COUNT)                 // the last sorted queue's length

// Spreads the low 2 bits of v to bits 0 and 3.
uint spread2(uint v) { return (v & 1u) | ((v & 2u) << 2u); }

uint rayKey(vec3 origin, vec3 direction, vec3 sceneMin, vec3 cellsPerUnit)
{
    uvec3 cell = uvec3(clamp((origin - sceneMin) * cellsPerUnit, vec3(0.0), vec3(3.0)));
    uint morton = spread2(cell.x) | (spread2(cell.y) << 1u) | (spread2(cell.z) << 2u);
    uint octant = (direction.x < 0.0 ? 1u : 0u) | (direction.y < 0.0 ? 2u : 0u) | (direction.z < 0.0 ? 4u : 0u);
    return (octant << 6u) | morton;
}

#endif
