// Order-independent transparency's per-pixel storage (OitPass, shared/OitLayers.h): the blended
// fragments' depth keys and the tail in `oitPixels`, the colours of the kept layers in
// `oitColours`, the fragment count in `uOitCount`. Cleared to zero every frame.
#include "shared/OitLayers.h"

layout(std430, binding = 6) coherent buffer OitPixels { uint oitPixels[]; };
layout(std430, binding = 7) buffer OitColours { uvec2 oitColours[]; };
layout(binding = 1, r32ui) coherent uniform uimage2D uOitCount;
uniform int uOitWidth;

uint oitPixel(ivec2 p) { return uint(p.y) * uint(uOitWidth) + uint(p.x); }

/// A depth as a key that grows towards the camera, never 0 (the empty layer): the bits of a
/// depth in [0, 1] grow with it, so their complement falls, and is at least ~bits(1.0).
uint oitKey(float depth) { return ~floatBitsToUint(clamp(depth, 0.0, 1.0)); }
