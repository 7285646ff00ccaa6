#version 450
// One level of the depth pyramid (renderer/passes/HiZPass): level 0 copies the depth buffer;
// each texel of a coarser level is the farthest (NEAREST: the nearest) of the 2x2 texels of the
// level below, plus the row or column that level's odd size leaves over, taken by the last texel.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D uDepth;               // level 0's source
layout(binding = 0, r32f) uniform readonly image2D uFiner;  // level uLevel - 1
layout(binding = 1, r32f) uniform writeonly image2D uLevelOut;

uniform int uLevel;

void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uLevelOut);
    if (p.x >= size.x || p.y >= size.y)
        return;
    if (uLevel == 0) {
        imageStore(uLevelOut, p, vec4(texelFetch(uDepth, p, 0).r));
        return;
    }
    ivec2 finer = imageSize(uFiner);
    // The texels of the finer level this one covers: 2p and 2p + 1, and up to its edge for the
    // last row and column (3 where the finer size is odd, 1 where it is 1).
    ivec2 first = min(2 * p, finer - 1);
    ivec2 last = min(ivec2(p.x == size.x - 1 ? finer.x - 1 : 2 * p.x + 1, p.y == size.y - 1 ? finer.y - 1 : 2 * p.y + 1),
                     finer - 1);
#ifdef NEAREST
    float reduced = 1.0;
#else
    float reduced = 0.0;
#endif
    for (int y = first.y; y <= last.y; ++y)
        for (int x = first.x; x <= last.x; ++x) {
            float d = imageLoad(uFiner, ivec2(x, y)).r;
#ifdef NEAREST
            reduced = min(reduced, d);
#else
            reduced = max(reduced, d);
#endif
        }
    imageStore(uLevelOut, p, vec4(reduced));
}
