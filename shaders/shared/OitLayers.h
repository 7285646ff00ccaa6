// The per-pixel record of order-independent transparency (OitPass), shared by the C++ that sizes
// and clears it and the shaders that fill and resolve it (oit_layers.glsl, oit_resolve.comp).
#ifndef LUCENT_OIT_LAYERS_H
#define LUCENT_OIT_LAYERS_H
#include "Prelude.h"

SHARED_BEGIN

// Blended fragments kept exactly per pixel, nearest first. Four: a pane of double-sided glass is
// two layers, so two panes, or a glass in front of a window, resolve exactly; what lies beyond
// the fourth is seen through all four (at most 1/16 of the light is left behind four layers of
// alpha 0.5) and goes into the tail. Eight would hold deeper stacks exactly at 120 bytes a pixel
// instead of 72 (249 MB instead of 149 at 1920x1080).
#define OIT_LAYERS 4
// A pixel's uints in the layer buffer: OIT_LAYERS depth keys (nearest largest, 0 = empty), the
// mask of the layers whose colour was stored, then the tail's premultiplied red, green, blue and
// alpha sums in fixed point.
#define OIT_CLAIMS OIT_LAYERS
#define OIT_TAIL (OIT_LAYERS + 1)
#define OIT_PIXEL_UINTS (OIT_LAYERS + 5)
// The tail's fixed point: steps of 1/4096; a fragment adds at most OIT_TAIL_MAX per channel, so
// 256 fragments at that brightness still fit in 32 bits.
#define OIT_TAIL_SCALE 4096.0f
#define OIT_TAIL_MAX 4096.0f

SHARED_END

#endif
