// The binary BVH node shared by the C++ builders and traversal (renderer/bvh) and the GLSL
// traversal. 32 bytes; std430 and C++ agree on the layout (vec3 + uint packs into 16 bytes).
#ifndef LUCENT_BVH_NODE_H
#define LUCENT_BVH_NODE_H
#include "Prelude.h"

SHARED_BEGIN

/// nodes[0] is the root and nodes[1] is padding, so every sibling pair (2k, 2k+1) starts on a
/// 64-byte boundary of a 64-byte aligned array: one cache line fetches both children.
/// Interior node: triangleCount == 0, firstChildOrTriangle = index of the left child, the right
/// child is the next node. Leaf: triangleCount > 0 references into Bvh::triangleRefs starting at
/// firstChildOrTriangle.
struct GpuBvhNode
{
    vec3 min;
    uint firstChildOrTriangle;
    vec3 max;
    uint triangleCount;
};

SHARED_END
#endif
