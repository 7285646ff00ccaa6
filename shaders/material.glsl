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

/// The UV a texture slot samples (its UV set, then its KHR_texture_transform) and its screen
/// derivatives. The derivatives are taken of the vertex stage's UV sets and carried through the
/// slot's transform, not taken of the transformed UV: on Mesa 22's llvmpipe the helper
/// invocations of a 2x2 pixel quad read zeros from storage buffers (the material table), so the
/// derivatives of anything computed from the material were garbage wherever a quad straddles a
/// triangle edge. Textures there took a far too coarse mip, and every edge of a textured surface
/// showed as a row of blurred dashes (the built-in scene's floor along its diagonal;
/// test_renderer triangleEdgesDoNotShowOnTexturedSurfaces).
struct SlotCoords
{
    vec2 uv;
    vec2 dx, dy;
};

SlotCoords slotCoords(GpuMaterial m, int slot)
{
    bool second = ((m.uvSets >> slot) & 1) != 0;
    vec2 dx = second ? dFdx(vUv1) : dFdx(vUv), dy = second ? dFdy(vUv1) : dFdy(vUv);
    vec3 uv = vec3(second ? vUv1 : vUv, 1.0);
    vec3 rowU = m.uvTransform[slot * 2].xyz, rowV = m.uvTransform[slot * 2 + 1].xyz;
    SlotCoords c;
    c.uv = vec2(dot(rowU, uv), dot(rowV, uv));
    c.dx = vec2(dot(rowU.xy, dx), dot(rowV.xy, dx));
    c.dy = vec2(dot(rowU.xy, dy), dot(rowV.xy, dy));
    return c;
}

/// A material texture at `c`: trilinear by the slot's own derivatives, biased by
/// uTextureLodBias (scaling the derivatives by 2^bias moves the mip level by bias).
vec4 sampleSlot(sampler2D tex, SlotCoords c)
{
    float scale = exp2(uTextureLodBias);
    return textureGrad(tex, c.uv, c.dx * scale, c.dy * scale);
}

vec4 sampleSlot(sampler2D tex, GpuMaterial m, int slot)
{
    return sampleSlot(tex, slotCoords(m, slot));
}

/// Base colour: factor x texture (sRGB, sampled as linear) x COLOR_0.
vec4 baseColor(GpuMaterial m)
{
    vec4 c = m.baseColorFactor * vColor;
    if (m.baseColorTexture >= 0)
        c *= sampleSlot(uBaseColorTex, m, TEXTURE_SLOT_BASE_COLOR);
    return c;
}
