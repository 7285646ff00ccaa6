// Cook-Torrance GGX specular + Lambert diffuse for glTF metallic-roughness.
const float PI = 3.14159265358979;

float distributionGgx(float NdotH, float alpha)
{
    float a2 = alpha * alpha;
    float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

// Height-correlated Smith visibility term V = G / (4 NdotL NdotV).
float visibilitySmithGgx(float NdotL, float NdotV, float alpha)
{
    float a2 = alpha * alpha;
    float gv = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
    float gl = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-6);
}

vec3 fresnelSchlick(vec3 f0, vec3 f90, float VdotH)
{
    return f0 + (f90 - f0) * pow(1.0 - VdotH, 5.0);
}

/// Reflected radiance per unit incoming irradiance (already multiplied by NdotL), from the
/// lobes' colours: diffuseAlbedo = (1 - metallic) * albedo, f0/f90 the specular reflectance at
/// normal and grazing incidence (metals: their albedo and 1).
vec3 evaluateBrdfF0(vec3 N, vec3 V, vec3 L, vec3 diffuseAlbedo, vec3 f0, float f90, float roughness)
{
    float NdotL = max(dot(N, L), 0.0);
    if (NdotL <= 0.0)
        return vec3(0.0);
    vec3 H = normalize(V + L);
    float NdotV = max(dot(N, V), 1e-4);
    float NdotH = max(dot(N, H), 0.0);
    float VdotH = max(dot(V, H), 0.0);
    float alpha = max(roughness * roughness, 2e-3);
    vec3 F = fresnelSchlick(f0, vec3(f90), VdotH);
    vec3 specular = F * distributionGgx(NdotH, alpha) * visibilitySmithGgx(NdotL, NdotV, alpha);
    vec3 diffuse = (1.0 - F) * diffuseAlbedo / PI;
    return (diffuse + specular) * NdotL;
}
