// What a rasterized fragment's material says about its surface (glTF metallic-roughness with
// normal, occlusion and emissive maps, KHR_materials_specular/ior), shared by the G-buffer pass
// and the forward pass of blended surfaces so the two shade alike. Needs material.glsl and the
// vertex stage's vWorldPos, vNormal and vTangent.
#include "usable_normal.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec4 vTangent;

struct SurfaceParams
{
    vec4 albedo;      // base colour and alpha
    vec3 geomN;       // interpolated normal, turned to the viewer on double-sided back faces
    vec3 N;           // shading normal (normal map applied)
    vec3 diffuseAlbedo; // (1 - metallic) * albedo: what the Lambert lobe reflects
    vec3 f0;          // reflectance at normal incidence (dielectric or metal)
    float f90;        // reflectance at grazing incidence
    float roughness;
    float ao;         // occlusion map, 1 without one
    vec3 emissive;
    bool unlit;       // KHR_materials_unlit: albedo is the colour, no light
};

vec3 shadingNormal(GpuMaterial m, vec3 geomN)
{
    if (m.normalTexture < 0)
        return geomN;
    SlotCoords coords = slotCoords(m, TEXTURE_SLOT_NORMAL);
    vec3 t = sampleSlot(uNormalTex, coords).xyz * 2.0 - 1.0;
    t.xy *= m.normalScale;
    vec3 T, B;
    if (dot(vTangent.xyz, vTangent.xyz) > 1e-12) {
        T = normalize(vTangent.xyz - geomN * dot(geomN, vTangent.xyz));
        B = cross(geomN, T) * (vTangent.w < 0.0 ? -1.0 : 1.0);
    } else {
        // No tangents in the file: derive the frame from screen-space derivatives.
        vec3 dp1 = dFdx(vWorldPos), dp2 = dFdy(vWorldPos);
        vec2 du1 = coords.dx, du2 = coords.dy;
        vec3 dp2perp = cross(dp2, geomN), dp1perp = cross(geomN, dp1);
        T = dp2perp * du1.x + dp1perp * du2.x;
        B = dp2perp * du1.y + dp1perp * du2.y;
        float invmax = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-20));
        T *= invmax;
        B *= invmax;
    }
    return normalize(mat3(T, B, geomN) * t);
}

/// The surface of this fragment; `albedo.a` below the mask cutoff is the caller's to discard.
SurfaceParams surfaceParams(GpuMaterial m)
{
    SurfaceParams s;
    s.albedo = baseColor(m);
    s.unlit = m.unlit != 0;
    s.geomN = usableNormal(vNormal, vWorldPos);
    if (m.doubleSided != 0 && !gl_FrontFacing)
        s.geomN = -s.geomN;
    s.N = s.unlit ? s.geomN : shadingNormal(m, s.geomN);

    float metallic = m.metallic, roughness = m.roughness;
    if (m.metallicRoughnessTexture >= 0) {
        vec4 mr = sampleSlot(uMetallicRoughnessTex, m, TEXTURE_SLOT_METALLIC_ROUGHNESS);
        roughness *= mr.g;
        metallic *= mr.b;
    }
    s.roughness = clamp(roughness, 0.03, 1.0);
    metallic = clamp(metallic, 0.0, 1.0);
    s.ao = 1.0;
    if (m.occlusionTexture >= 0)
        s.ao = 1.0 + m.occlusionStrength * (sampleSlot(uOcclusionTex, m, TEXTURE_SLOT_OCCLUSION).r - 1.0);

    // Dielectric reflectance at normal incidence from the IOR, tinted and scaled by
    // KHR_materials_specular (1.5 and white give glTF's default 0.04).
    float r0 = (m.specularIor.a - 1.0) / (m.specularIor.a + 1.0);
    vec3 dielectricF0 = min(vec3(r0 * r0) * m.specularIor.rgb, vec3(1.0));
    s.f0 = mix(dielectricF0, s.albedo.rgb, metallic);
    s.f90 = mix(m.specularWeight, 1.0, metallic);
    s.diffuseAlbedo = (1.0 - metallic) * s.albedo.rgb;

    s.emissive = m.emissive.rgb;
    if (m.emissiveTexture >= 0)
        s.emissive *= sampleSlot(uEmissiveTex, m, TEXTURE_SLOT_EMISSIVE).rgb;
    return s;
}
