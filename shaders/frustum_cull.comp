#version 450
// Culling of the draw table (renderer/passes/CullPass): one invocation per record transforms the
// primitive's object-space box to clip space and writes the record's indirect command, with
// instanceCount 0 when the box lies entirely outside one of the six clip planes. The planes are
// tested in homogeneous clip space (-w <= x, y, z <= w) without dividing by w, so a box crossing
// the camera plane (corners with w <= 0) is judged by the same linear half-spaces and never
// culled wrongly. The near plane -w <= z is the looser of GL's two depth conventions.
//
// FIRST_PHASE (occlusion culling): a record in the frustum is drawn only if it was visible at the
// end of the last frame. SECOND_PHASE: every record in the frustum is tested against the depth
// pyramid of what the first phase drew (HiZPass: each texel the farthest depth under it); the
// ones it does not hide and the first phase did not draw go into the second phase's commands.
//
// Every visible record also sets its batch's draw count (the batch's size; the counts are cleared
// before each dispatch), which glMultiDrawElementsIndirectCount reads where the GL has
// ARB_indirect_parameters: a batch with no visible record is then no work at all.
#include "shared/CullRecord.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Records { GpuCullRecord records[]; };
layout(std430, binding = 1) readonly buffer Matrices { mat4 worlds[]; };
layout(std430, binding = 2) buffer Commands { GpuDrawCommand commands[]; };
layout(std430, binding = 3) buffer Visible { uint visibleCount; uint secondPhaseCount; };
#if defined(FIRST_PHASE) || defined(SECOND_PHASE)
layout(std430, binding = 4) buffer LastVisible { uint lastVisible[]; };
layout(std430, binding = 5) writeonly buffer SecondCommands { GpuDrawCommand secondCommands[]; };
#endif
// [batch]: the count for commands[], [uBatchCount + batch]: for secondCommands[].
layout(std430, binding = 6) readonly buffer BatchSizes { uint batchSizes[]; };
layout(std430, binding = 7) buffer DrawCounts { uint drawCounts[]; };
#ifdef SECOND_PHASE
layout(binding = 0) uniform sampler2D uHiZ; // r32f, GL's own (floor-sized) mip chain
#endif

uniform mat4 uViewProj;
uniform int uRecordCount;
uniform int uInstances; // instanceCount of a visible draw
uniform int uBatchCount;

// Bit i set: the point is outside plane i (x > w, x < -w, y > w, y < -w, z > w, z < -w).
uint outsidePlanes(vec4 c)
{
    return (c.x > c.w ? 1u : 0u) | (c.x < -c.w ? 2u : 0u) | (c.y > c.w ? 4u : 0u) | (c.y < -c.w ? 8u : 0u) |
           (c.z > c.w ? 16u : 0u) | (c.z < -c.w ? 32u : 0u);
}

#ifdef SECOND_PHASE
// Whether the pyramid hides the screen rectangle [lo, hi] (NDC xy) at window depth `nearest`.
bool hiddenByPyramid(vec2 lo, vec2 hi, float nearest)
{
    ivec2 size0 = textureSize(uHiZ, 0);
    // One pixel more on each side: the G-buffer was drawn with TAA's sub-pixel jitter, and the
    // rasterizer covers pixel centres the box's rectangle only touches.
    ivec2 p0 = clamp(ivec2(floor((lo * 0.5 + 0.5) * vec2(size0))) - 1, ivec2(0), size0 - 1);
    ivec2 p1 = clamp(ivec2(floor((hi * 0.5 + 0.5) * vec2(size0))) + 1, ivec2(0), size0 - 1);
    int levels = textureQueryLevels(uHiZ);
    // The finest level at which the rectangle spans at most 2x2 texels. A level's last texel
    // also covers the odd row or column its parent level drops, so a pixel maps to
    // min(p >> level, size - 1).
    for (int level = 0; level < levels; ++level) {
        ivec2 size = textureSize(uHiZ, level);
        ivec2 t0 = min(p0 >> level, size - 1), t1 = min(p1 >> level, size - 1);
        if (t1.x - t0.x > 1 || t1.y - t0.y > 1)
            continue;
        float farthest = max(max(texelFetch(uHiZ, t0, level).r, texelFetch(uHiZ, ivec2(t1.x, t0.y), level).r),
                             max(texelFetch(uHiZ, ivec2(t0.x, t1.y), level).r, texelFetch(uHiZ, t1, level).r));
        return nearest > farthest;
    }
    return false;
}
#endif

void main()
{
    uint r = gl_GlobalInvocationID.x;
    if (r >= uint(uRecordCount))
        return;
    GpuCullRecord rec = records[r];
    bool visible = true;
#ifdef SECOND_PHASE
    bool occluded = false;
#endif
    if (rec.alwaysVisible == 0u) {
        mat4 m = uViewProj * worlds[rec.instance];
        vec3 extent = rec.boundsMax - rec.boundsMin;
        vec4 origin = m * vec4(rec.boundsMin, 1.0);
        vec4 ex = m[0] * extent.x, ey = m[1] * extent.y, ez = m[2] * extent.z;
        // A plane all eight corners are outside of culls the box; NaN corners are outside of none.
        uint outside = 63u;
        vec3 lo = vec3(1e30), hi = vec3(-1e30);
        bool behindCamera = false;
        for (int k = 0; k < 8; ++k) {
            vec4 c = origin + ((k & 1) != 0 ? ex : vec4(0.0)) + ((k & 2) != 0 ? ey : vec4(0.0)) +
                     ((k & 4) != 0 ? ez : vec4(0.0));
            outside &= outsidePlanes(c);
            // A corner at or behind the camera plane has no screen position: such a box is
            // never hidden. (NaN compares false, so a NaN corner also counts as behind.)
            if (!(c.w > 1e-6))
                behindCamera = true;
            else {
                lo = min(lo, c.xyz / c.w);
                hi = max(hi, c.xyz / c.w);
            }
        }
        visible = outside == 0u;
#ifdef SECOND_PHASE
        if (visible && !behindCamera)
            occluded = hiddenByPyramid(lo.xy, hi.xy, lo.z * 0.5 + 0.5);
#endif
    }
    GpuDrawCommand visibleCommand = GpuDrawCommand(rec.indexCount, uint(uInstances), rec.firstIndex, rec.baseVertex, rec.instance);
    GpuDrawCommand culledCommand = GpuDrawCommand(rec.indexCount, 0u, rec.firstIndex, rec.baseVertex, rec.instance);
#if defined(FIRST_PHASE)
    visible = visible && lastVisible[r] != 0u;
#elif defined(SECOND_PHASE)
    // commands[] still holds the first phase's answer.
    bool drawnFirst = commands[r].instanceCount != 0u;
    bool visibleNow = visible && !occluded;
    lastVisible[r] = visibleNow ? 1u : 0u;
    bool drawNow = visibleNow && !drawnFirst;
    secondCommands[r] = drawNow ? visibleCommand : culledCommand;
    if (drawNow) {
        atomicAdd(secondPhaseCount, 1u);
        drawCounts[uint(uBatchCount) + rec.batch] = batchSizes[rec.batch]; // all writers write the same
    }
    visible = drawnFirst || visibleNow;
#endif
    commands[r] = visible ? visibleCommand : culledCommand;
    if (visible) {
        atomicAdd(visibleCount, 1u);
        drawCounts[rec.batch] = batchSizes[rec.batch];
    }
}
