// std430 structs shared by the C++ upload code and the shaders. Sizes and offsets are
// static_assert-ed in renderer/scene/GpuTypesCheck.cpp: change both sides together.
#ifndef LUCENT_GPU_TYPES_H
#define LUCENT_GPU_TYPES_H
#include "Prelude.h"

SHARED_BEGIN

#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

#define ALPHA_OPAQUE 0
#define ALPHA_MASK 1
#define ALPHA_BLEND 2

#define TEXTURE_SLOT_BASE_COLOR 0
#define TEXTURE_SLOT_METALLIC_ROUGHNESS 1
#define TEXTURE_SLOT_NORMAL 2
#define TEXTURE_SLOT_OCCLUSION 3
#define TEXTURE_SLOT_EMISSIVE 4
#define TEXTURE_SLOT_COUNT 5

/// One material, 288 bytes. Texture fields are slots into the renderer's texture table, -1 = none.
struct GpuMaterial
{
    vec4 baseColorFactor;
    vec4 emissive;        // rgb = emissiveFactor * emissiveStrength, a unused
    float metallic;
    float roughness;
    float normalScale;
    float occlusionStrength;
    int baseColorTexture;
    int metallicRoughnessTexture;
    int normalTexture;
    int occlusionTexture;
    int emissiveTexture;
    int alphaMode;
    float alphaCutoff;
    int doubleSided;
    int uvSets;   // bit i set: texture slot i samples TEXCOORD_1, else TEXCOORD_0
    int unlit;    // KHR_materials_unlit: output the base colour as is
    float specularWeight; // KHR_materials_specular factor: the dielectric lobe's F90
    float transmission; // KHR_materials_transmission factor (the path tracer refracts by it)
    // KHR_texture_transform per slot: rows of the 2x3 affine map, uv' = (dot(r0.xyz, uv1), dot(r1.xyz, uv1))
    vec4 uvTransform[TEXTURE_SLOT_COUNT * 2];
    vec4 specularIor; // rgb = KHR_materials_specular colour * factor, a = KHR_materials_ior
    // KHR_materials_volume: rgb = the medium's attenuation coefficient per unit of world length,
    // -ln(attenuationColor) / attenuationDistance (0: no absorption); a = thicknessFactor, 0 for a
    // thin-walled surface (no medium behind it, transmission does not refract).
    vec4 volume;
};

/// One punctual light in world space, 64 bytes.
struct GpuLight
{
    vec4 positionType;    // xyz position, w = LIGHT_*
    vec4 directionRange;  // xyz direction the light points along, w = range (0: infinite)
    vec4 colorIntensity;  // rgb colour * intensity, a unused
    vec4 cone;            // x = cos outer, y = 1 / max(cos inner - cos outer, 1e-4), z = casts shadow
};

SHARED_END
#endif
