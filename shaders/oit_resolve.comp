#version 450 core
// Order-independent transparency's resolve (renderer/passes/OitPass): each pixel's blended
// layers composited front to back over the lit opaque image, as "over" blending with
// premultiplied alpha does drawn back to front in sorted order. The gather's insertion chain
// (oit_gather.glsl) left the kept layers sorted nearest first, so they are read in order.
// Fragments beyond them (the tail: every one farther than the last kept layer) were summed;
// they come in as one layer behind the kept ones, weighted-average style (Bavoil and Myers
// 2008): the tail's colour is its alpha-weighted mean colour, its alpha 1 - (1 - mean alpha)^n
// for its n fragments. Exact when the tail's fragments agree in colour and alpha; otherwise
// off by at most the light left behind the kept layers times the spread of the tail's colours.
// Pixels no blended fragment reached are not touched.
layout(local_size_x = 8, local_size_y = 8) in;

#include "oit_layers.glsl"

layout(binding = 0, rgba16f) uniform image2D uColor;
uniform ivec2 uSize;

void main()
{
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= uSize.x || p.y >= uSize.y)
        return;
    const uint count = imageLoad(uOitCount, p).x;
    if (count == 0u)
        return;
    const uint pixel = oitPixel(p);
    const uint base = pixel * uint(OIT_PIXEL_UINTS);
    const uint claims = oitPixels[base + uint(OIT_CLAIMS)];
    vec3 sum = vec3(0.0); // premultiplied light of the layers so far
    float transmittance = 1.0;
    for (int i = 0; i < OIT_LAYERS; ++i) {
        if (oitPixels[base + uint(i)] == 0u)
            break;
        if ((claims & (1u << uint(i))) == 0u)
            continue; // no fragment stored a colour here (cannot happen when both phases agree)
        const uvec2 stored = oitColours[pixel * uint(OIT_LAYERS) + uint(i)];
        const vec4 layer = vec4(unpackHalf2x16(stored.x), unpackHalf2x16(stored.y));
        sum += transmittance * layer.rgb;
        transmittance *= 1.0 - layer.a;
    }
    // Every fragment counted but not stored went to the tail.
    const uint tailCount = count - min(uint(bitCount(claims)), count);
    const float tailAlphaSum = float(oitPixels[base + uint(OIT_TAIL) + 3u]) / OIT_TAIL_SCALE;
    if (tailCount > 0u && tailAlphaSum > 0.0) {
        const vec3 tailLight = vec3(oitPixels[base + uint(OIT_TAIL)], oitPixels[base + uint(OIT_TAIL) + 1u],
                                    oitPixels[base + uint(OIT_TAIL) + 2u]) / OIT_TAIL_SCALE;
        const float meanAlpha = min(tailAlphaSum / float(tailCount), 1.0);
        const float tailAlpha = 1.0 - pow(1.0 - meanAlpha, float(tailCount));
        sum += transmittance * (tailLight / tailAlphaSum) * tailAlpha;
        transmittance *= 1.0 - tailAlpha;
    }
    const vec4 behind = imageLoad(uColor, p);
    imageStore(uColor, p, vec4(sum + transmittance * behind.rgb, behind.a));
}
