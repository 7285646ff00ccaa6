#version 450 core
// Forward PBR shading into the linear HDR target: glTF metallic-roughness with normal,
// occlusion and emissive maps, punctual lights, a shadowed directional light and ambient.
#include "material.glsl"
#include "brdf.glsl"
#include "lights.glsl"
#include "shadow.glsl"

in vec3 vWorldPos;
in vec3 vNormal;
in vec4 vTangent;

uniform vec3 uCameraPos;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;
uniform int uAmbient; // 1: the sky/ground ambient term here; 0: VXGI adds indirect light later

layout(location = 0) out vec4 outColor;
// The G-buffer ConeTracePass reads (attachments exist only while VXGI is on).
layout(location = 1) out vec4 outNormalRoughness;
layout(location = 2) out vec4 outDiffuseColor;
layout(location = 3) out vec4 outSpecularColor;

vec3 shadingNormal(GpuMaterial m, vec3 geomN)
{
    if (m.normalTexture < 0)
        return geomN;
    vec2 uv = slotUv(m, TEXTURE_SLOT_NORMAL);
    vec3 t = texture(uNormalTex, uv).xyz * 2.0 - 1.0;
    t.xy *= m.normalScale;
    vec3 T, B;
    if (dot(vTangent.xyz, vTangent.xyz) > 1e-12) {
        T = normalize(vTangent.xyz - geomN * dot(geomN, vTangent.xyz));
        B = cross(geomN, T) * (vTangent.w < 0.0 ? -1.0 : 1.0);
    } else {
        // No tangents in the file: derive the frame from screen-space derivatives.
        vec3 dp1 = dFdx(vWorldPos), dp2 = dFdy(vWorldPos);
        vec2 du1 = dFdx(uv), du2 = dFdy(uv);
        vec3 dp2perp = cross(dp2, geomN), dp1perp = cross(geomN, dp1);
        T = dp2perp * du1.x + dp1perp * du2.x;
        B = dp2perp * du1.y + dp1perp * du2.y;
        float invmax = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-20));
        T *= invmax;
        B *= invmax;
    }
    return normalize(mat3(T, B, geomN) * t);
}

void main()
{
    GpuMaterial m = currentMaterial();
    vec4 albedo = baseColor(m);
    if (m.alphaMode == ALPHA_MASK && albedo.a < m.alphaCutoff)
        discard;

    if (m.unlit != 0) {
        outColor = vec4(albedo.rgb, m.alphaMode == ALPHA_BLEND ? albedo.a : 1.0);
        outNormalRoughness = vec4(normalize(vNormal), 1.0);
        outDiffuseColor = vec4(0.0); // unlit: no light reflected
        outSpecularColor = vec4(0.0);
        return;
    }

    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 geomN = normalize(vNormal);
    if (m.doubleSided != 0 && !gl_FrontFacing)
        geomN = -geomN;
    vec3 N = shadingNormal(m, geomN);

    float metallic = m.metallic, roughness = m.roughness;
    if (m.metallicRoughnessTexture >= 0) {
        vec4 mr = texture(uMetallicRoughnessTex, slotUv(m, TEXTURE_SLOT_METALLIC_ROUGHNESS));
        roughness *= mr.g;
        metallic *= mr.b;
    }
    roughness = clamp(roughness, 0.03, 1.0);
    metallic = clamp(metallic, 0.0, 1.0);
    float ao = 1.0;
    if (m.occlusionTexture >= 0)
        ao = 1.0 + m.occlusionStrength * (texture(uOcclusionTex, slotUv(m, TEXTURE_SLOT_OCCLUSION)).r - 1.0);

    // Dielectric reflectance at normal incidence from the IOR, tinted and scaled by
    // KHR_materials_specular (1.5 and white give glTF's default 0.04).
    float r0 = (m.specularIor.a - 1.0) / (m.specularIor.a + 1.0);
    vec3 dielectricF0 = min(vec3(r0 * r0) * m.specularIor.rgb, vec3(1.0));

    vec3 color = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 L;
        vec3 radiance = incidentLight(lights[i], vWorldPos, L);
        if (i == uShadowLight)
            radiance *= directionalShadow(vWorldPos, geomN, L);
        else
            radiance *= pointShadow(i, vWorldPos, geomN, lights[i].positionType.xyz);
        color += evaluateBrdf(N, V, L, albedo.rgb, metallic, roughness, dielectricF0, m.specularWeight) * radiance;
    }
    // A sky/ground hemisphere stands in for indirect light until VXGI replaces this term:
    // diffuse sees it along N, the specular lobe along the reflected view ray.
    vec3 f0 = mix(dielectricF0, albedo.rgb, metallic);
    vec3 R = reflect(-V, N);
    vec3 ambientDiffuse = mix(uGroundAmbient, uSkyAmbient, N.y * 0.5 + 0.5);
    vec3 ambientSpecular = mix(uGroundAmbient, uSkyAmbient, smoothstep(-0.2, 0.2, R.y));
    vec3 diffuseColor = albedo.rgb * (1.0 - metallic) * (1.0 - f0) * ao;
    vec3 specularColor = f0 * ao;
    if (uAmbient != 0)
        color += ambientDiffuse * diffuseColor + ambientSpecular * specularColor;
    outNormalRoughness = vec4(N, roughness);
    outDiffuseColor = vec4(diffuseColor, 1.0);
    outSpecularColor = vec4(specularColor, 1.0);

    vec3 emissive = m.emissive.rgb;
    if (m.emissiveTexture >= 0)
        emissive *= texture(uEmissiveTex, slotUv(m, TEXTURE_SLOT_EMISSIVE)).rgb;
    color += emissive;

    outColor = vec4(color, m.alphaMode == ALPHA_BLEND ? albedo.a : 1.0);
}
