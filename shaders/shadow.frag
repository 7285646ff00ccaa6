#version 450 core
// Depth-only shadow pass; masked materials cut their holes here too.
#include "material.glsl"
void main()
{
    GpuMaterial m = currentMaterial();
    if (m.alphaMode == ALPHA_MASK && baseColor(m).a < m.alphaCutoff)
        discard;
}
