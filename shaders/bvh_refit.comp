#version 450
// Refits a BVH's boxes to moved vertices, bottom-up in one dispatch (renderer/passes/BvhRefitPass):
// one invocation per leaf computes the leaf's box from its triangles, then climbs towards the
// root. At each parent the two children's invocations meet at an atomic counter; the first to
// arrive stops, the second (whose sibling's box is then written) computes the parent and climbs
// on. Only core GL 4.3 features: storage buffers, atomicAdd, memoryBarrierBuffer.
#include "shared/BvhNode.h"

layout(local_size_x = 64) in;

// coherent: a box written by one invocation is read by another (its sibling's) in this dispatch.
layout(std430, binding = 0) coherent buffer Nodes { GpuBvhNode nodes[]; };
layout(std430, binding = 1) readonly buffer Parents { uint parents[]; };     // ~0u for the root
layout(std430, binding = 2) readonly buffer Leaves { uint leaves[]; };       // leaf node indices
layout(std430, binding = 3) coherent buffer Arrivals { uint arrivals[]; };   // by node, zeroed
layout(std430, binding = 4) readonly buffer TriangleRefs { uint triangleRefs[]; };
layout(std430, binding = 5) readonly buffer TriangleVertices { uint triangleVertices[]; }; // 3 per triangle
layout(std430, binding = 6) readonly buffer Vertices { float vertexData[]; };

uniform int leafCount;
uniform int vertexCount;
uniform int vertexStride;   // floats per vertex
uniform int positionOffset; // floats from a vertex's start to its position

bool finitePoint(vec3 p)
{
    uvec3 exponent = floatBitsToUint(p) & 0x7f800000u; // all ones: infinite or NaN
    return all(notEqual(exponent, uvec3(0x7f800000u)));
}

void main()
{
    uint leafIndex = gl_GlobalInvocationID.x;
    if (leafIndex >= uint(leafCount))
        return;
    uint node = leaves[leafIndex];
    const float floatMax = uintBitsToFloat(0x7f7fffffu);
    vec3 lo = vec3(floatMax), hi = vec3(-floatMax);
    uint first = nodes[node].firstChildOrTriangle, count = nodes[node].triangleCount;
    for (uint k = 0u; k < count; ++k) {
        uint triangle = triangleRefs[first + k];
        vec3 p[3];
        bool valid = true;
        for (int j = 0; j < 3; ++j) {
            uint v = triangleVertices[3u * triangle + uint(j)];
            if (v >= uint(vertexCount)) {
                valid = false;
                break;
            }
            uint at = v * uint(vertexStride) + uint(positionOffset);
            p[j] = vec3(vertexData[at], vertexData[at + 1u], vertexData[at + 2u]);
            valid = valid && finitePoint(p[j]);
        }
        // As on the CPU (refitBvh): a triangle that is no longer finite stays out of the box.
        if (valid) {
            lo = min(lo, min(p[0], min(p[1], p[2])));
            hi = max(hi, max(p[0], max(p[1], p[2])));
        }
    }
    nodes[node].min = lo;
    nodes[node].max = hi;

    for (;;) {
        uint parent = parents[node];
        if (parent == 0xffffffffu)
            break;
        // Publish this box before the counter says it is there.
        memoryBarrierBuffer();
        if (atomicAdd(arrivals[parent], 1u) == 0u)
            break; // the sibling is still on its way up and will finish the parent
        memoryBarrierBuffer();
        uint sibling = node ^ 1u; // pairs start at even indices
        lo = min(lo, nodes[sibling].min);
        hi = max(hi, nodes[sibling].max);
        nodes[parent].min = lo;
        nodes[parent].max = hi;
        node = parent;
    }
}
