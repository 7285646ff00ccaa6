// The fragment half of order-independent transparency (forward.frag with OIT, OitPass). Each
// blended surface is drawn twice with the same program, so both draws see the same fragments
// and depths:
//  phase 0: every fragment counts itself and inserts its depth key into the pixel's
//           OIT_LAYERS sorted keys by a chain of atomicMax: a key that displaces a farther one
//           carries that one on to the next layer. Whatever the order the fragments arrive
//           in, layer i ends up holding the (i+1)-th nearest key; keys past the last layer fall
//           off: those fragments are the tail.
//  phase 1: every fragment is shaded once; one whose key is among the kept ones claims that
//           layer (a bit of the pixel's claim mask, so two fragments at one depth take two
//           layers) and stores its premultiplied colour there; the others add theirs to the
//           tail's fixed-point sums (oit_resolve.comp averages them into one layer behind the
//           kept ones).
#include "oit_layers.glsl"

uniform int uOitPhase;

void oitInsert()
{
    const ivec2 p = ivec2(gl_FragCoord.xy);
    imageAtomicAdd(uOitCount, p, 1u);
    const uint base = oitPixel(p) * uint(OIT_PIXEL_UINTS);
    uint key = oitKey(gl_FragCoord.z);
    for (int i = 0; i < OIT_LAYERS; ++i) {
        const uint old = atomicMax(oitPixels[base + uint(i)], key);
        if (old == 0u)
            return; // an empty layer took it
        key = min(old, key); // the farther of the two moves on
    }
}

void oitStore(vec4 color)
{
    // Premultiplied, finite and within half-float range (the target's format).
    vec3 c = color.rgb;
    if (any(isnan(c)) || any(isinf(c)))
        c = vec3(0.0);
    const float a = clamp(color.a, 0.0, 1.0);
    const vec4 premultiplied = vec4(clamp(c * a, vec3(0.0), vec3(65504.0)), a);
    const ivec2 p = ivec2(gl_FragCoord.xy);
    const uint pixel = oitPixel(p);
    const uint base = pixel * uint(OIT_PIXEL_UINTS);
    const uint key = oitKey(gl_FragCoord.z);
    for (int i = 0; i < OIT_LAYERS; ++i) {
        const uint k = oitPixels[base + uint(i)];
        if (k < key)
            break; // the layers are nearest first: this one and all after are farther
        if (k == key) {
            const uint bit = 1u << uint(i);
            if ((atomicOr(oitPixels[base + uint(OIT_CLAIMS)], bit) & bit) == 0u) {
                oitColours[pixel * uint(OIT_LAYERS) + uint(i)] =
                    uvec2(packHalf2x16(premultiplied.rg), packHalf2x16(premultiplied.ba));
                return;
            }
        }
    }
    const vec4 tail = min(premultiplied, vec4(OIT_TAIL_MAX)) * OIT_TAIL_SCALE + 0.5;
    atomicAdd(oitPixels[base + uint(OIT_TAIL)], uint(tail.r));
    atomicAdd(oitPixels[base + uint(OIT_TAIL) + 1u], uint(tail.g));
    atomicAdd(oitPixels[base + uint(OIT_TAIL) + 2u], uint(tail.b));
    atomicAdd(oitPixels[base + uint(OIT_TAIL) + 3u], uint(tail.a));
}
