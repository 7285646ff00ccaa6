// Material table and texture fetches shared by the passes that shade or clip by alpha.
#include "shared/GpuTypes.h"

layout(std430, binding = 0) readonly buffer Materials { GpuMaterial materials[]; };

uniform int uMaterial;
// One sampler per glTF texture slot; unbound slots get the renderer's neutral 1x1 textures.
layout(binding = 0) uniform sampler2D uBaseColorTex;
layout(binding = 1) uniform sampler2D uMetallicRoughnessTex;
layout(binding = 2) uniform sampler2D uNormalTex;
layout(binding = 3) uniform sampler2D uOcclusionTex;
layout(binding = 4) uniform sampler2D uEmissiveTex;

GpuMaterial currentMaterial()
{
    return materials[uMaterial];
}

vec4 baseColor(GpuMaterial m, vec2 uv)
{
    vec4 c = m.baseColorFactor;
    if (m.baseColorTexture >= 0)
        c *= texture(uBaseColorTex, uv); // sRGB texture: sampled as linear
    return c;
}
