#version 450
// Frustum culling of the draw table (renderer/passes/CullPass): one invocation per record
// transforms the primitive's object-space box to clip space and writes the record's indirect
// command, with instanceCount 0 when the box lies entirely outside one of the six clip planes.
// The planes are tested in homogeneous clip space (-w <= x, y, z <= w) without dividing by w, so
// a box crossing the camera plane (corners with w <= 0) is judged by the same linear half-spaces
// and never culled wrongly. The near plane -w <= z is the looser of GL's two depth conventions.
#include "shared/CullRecord.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Records { GpuCullRecord records[]; };
layout(std430, binding = 1) readonly buffer Matrices { mat4 worlds[]; };
layout(std430, binding = 2) writeonly buffer Commands { GpuDrawCommand commands[]; };
layout(std430, binding = 3) buffer Visible { uint visibleCount; };

uniform mat4 uViewProj;
uniform int uRecordCount;
uniform int uInstances; // instanceCount of a visible draw

// Bit i set: the point is outside plane i (x > w, x < -w, y > w, y < -w, z > w, z < -w).
uint outsidePlanes(vec4 c)
{
    return (c.x > c.w ? 1u : 0u) | (c.x < -c.w ? 2u : 0u) | (c.y > c.w ? 4u : 0u) | (c.y < -c.w ? 8u : 0u) |
           (c.z > c.w ? 16u : 0u) | (c.z < -c.w ? 32u : 0u);
}

void main()
{
    uint r = gl_GlobalInvocationID.x;
    if (r >= uint(uRecordCount))
        return;
    GpuCullRecord rec = records[r];
    bool visible = true;
    if (rec.alwaysVisible == 0u) {
        mat4 m = uViewProj * worlds[rec.instance];
        vec3 extent = rec.boundsMax - rec.boundsMin;
        vec4 origin = m * vec4(rec.boundsMin, 1.0);
        vec4 ex = m[0] * extent.x, ey = m[1] * extent.y, ez = m[2] * extent.z;
        // A plane all eight corners are outside of culls the box; NaN corners are outside of none.
        uint outside = 63u;
        for (int k = 0; k < 8; ++k) {
            vec4 c = origin + ((k & 1) != 0 ? ex : vec4(0.0)) + ((k & 2) != 0 ? ey : vec4(0.0)) +
                     ((k & 4) != 0 ? ez : vec4(0.0));
            outside &= outsidePlanes(c);
        }
        visible = outside == 0u;
    }
    commands[r] = GpuDrawCommand(rec.indexCount, visible ? uint(uInstances) : 0u, rec.firstIndex, rec.baseVertex, 0u);
    if (visible)
        atomicAdd(visibleCount, 1u);
}
