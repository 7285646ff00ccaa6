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
// Mip level bias for material textures: log2 of the render scale under the temporal upscaler,
// so a half-size frame samples the mips the output needs (its jitter keeps them from aliasing).
uniform float uTextureLodBias;

// Interpolated vertex attributes every material lookup needs (written by mesh.vert).
in vec2 vUv;
in vec2 vUv1;
in vec4 vColor;

GpuMaterial currentMaterial()
{
    return materials[uMaterial];
}

/// The UV a texture slot samples: its UV set, then its KHR_texture_transform.
vec2 slotUv(GpuMaterial m, int slot)
{
    vec3 uv = vec3(((m.uvSets >> slot) & 1) != 0 ? vUv1 : vUv, 1.0);
    return vec2(dot(m.uvTransform[slot * 2].xyz, uv), dot(m.uvTransform[slot * 2 + 1].xyz, uv));
}

/// Base colour: factor x texture (sRGB, sampled as linear) x COLOR_0.
vec4 baseColor(GpuMaterial m)
{
    vec4 c = m.baseColorFactor * vColor;
    if (m.baseColorTexture >= 0)
        c *= texture(uBaseColorTex, slotUv(m, TEXTURE_SLOT_BASE_COLOR), uTextureLodBias);
    return c;
}
