#version 450 core
// Voxelization (renderer/passes/VoxelizePass): each fragment is a point on a surface inside one
// voxel. It writes the radiance the surface sends out (direct light with the shadow map, plus
// emission) by imageAtomicMax of the float bits into one r32ui image per channel: positive
// floats order as their bits do, so the brightest surface in a voxel wins, whatever the order
// the fragments arrive in. VoxelMergePass turns the three images into the rgba16f grid.
#include "material.glsl"
#include "lights.glsl"
#include "shadow.glsl"
#define VOXEL_GRID_BINDING 6 // units 0-4: material textures, 5: the shadow map
#define VOXEL_ANISOTROPIC_BINDING 7
#include "voxel_cone.glsl"
#include "usable_normal.glsl"

const float PI = 3.14159265358979;

in vec3 vWorldPos;
in vec3 vNormal;

uniform ivec3 uGridSize; // voxels per axis (cubic voxels; the box is uGridSize voxels wide)
// 1: a further bounce, the diffuse light cone traced through the grid of the previous pass
// (bound as voxel_cone.glsl's uGrid) added to the direct light.
uniform int uIndirect;

layout(binding = 0, r32ui) uniform coherent uimage3D uVoxelR;
layout(binding = 1, r32ui) uniform coherent uimage3D uVoxelG;
layout(binding = 2, r32ui) uniform coherent uimage3D uVoxelB;

// Written into red with the radiance: marks the voxel occupied even where the surface is black
// or in shadow (0 means empty), far below anything a 16-bit float keeps.
const float OCCUPIED = 1e-30;

void main()
{
    GpuMaterial m = currentMaterial();
    vec3 N = usableNormal(vNormal, vWorldPos); // before any return: it takes derivatives
    vec4 albedo = baseColor(m);
    // Masked texels are holes; blended surfaces below half coverage let light through.
    if (m.alphaMode == ALPHA_MASK ? albedo.a < m.alphaCutoff : (m.alphaMode == ALPHA_BLEND && albedo.a < 0.5))
        return;
    vec3 uvw = (vWorldPos - uGridMin) / (uGridMax - uGridMin);
    ivec3 voxel = ivec3(floor(uvw * vec3(uGridSize)));
    if (any(lessThan(voxel, ivec3(0))) || any(greaterThanEqual(voxel, uGridSize)))
        return;

    vec3 radiance = vec3(0.0);
    if (m.unlit != 0) {
        radiance = albedo.rgb;
    } else {
        // Diffuse only: a voxel has no view direction. Metals, which have no diffuse lobe, keep
        // their emission and block light.
        vec3 diffuse = albedo.rgb * (1.0 - clamp(m.metallic, 0.0, 1.0)) / PI;
        for (int i = 0; i < uLightCount; ++i) {
            vec3 L;
            vec3 incident = incidentLight(lights[i], vWorldPos, L);
            float cosine = dot(N, L);
            // A double-sided surface is lit from either side.
            cosine = m.doubleSided != 0 ? abs(cosine) : max(cosine, 0.0);
            if (cosine <= 0.0)
                continue;
            vec3 side = cosine == dot(N, L) ? N : -N;
            if (i == uShadowLight)
                incident *= directionalShadow(vWorldPos - uShadowOrigin, side, L);
            else
                incident *= pointShadow(i, vWorldPos, side, lights[i].positionType.xyz);
            radiance += diffuse * incident * cosine;
        }
        if (uIndirect != 0)
            radiance += albedo.rgb * (1.0 - clamp(m.metallic, 0.0, 1.0)) * diffuseCones(vWorldPos + N * uVoxelSize, N);
        vec3 emissive = m.emissive.rgb;
        if (m.emissiveTexture >= 0)
            emissive *= sampleSlot(uEmissiveTex, m, TEXTURE_SLOT_EMISSIVE).rgb;
        radiance += emissive;
    }
    // Finite and within half-float range, so the merged grid holds no infinity or NaN.
    radiance = clamp(radiance, vec3(0.0), vec3(65000.0));
    if (any(isnan(radiance)))
        radiance = vec3(0.0);
    imageAtomicMax(uVoxelR, voxel, floatBitsToUint(max(radiance.r, OCCUPIED)));
    imageAtomicMax(uVoxelG, voxel, floatBitsToUint(radiance.g));
    imageAtomicMax(uVoxelB, voxel, floatBitsToUint(radiance.b));
}
