#version 450 core
// Forward PBR shading of the blended surfaces (renderer/passes/ForwardPass), drawn back to front
// over the deferred image: direct light, the sky/ground ambient term and emission, with alpha.
#include "material.glsl"
#include "brdf.glsl"
#include "lights.glsl"
#include "shadow.glsl"
#include "direct_light.glsl"
#include "surface.glsl"

uniform vec3 uCameraPos;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;

layout(location = 0) out vec4 outColor;

void main()
{
    GpuMaterial m = currentMaterial();
    SurfaceParams s = surfaceParams(m);
    if (m.alphaMode == ALPHA_MASK && s.albedo.a < m.alphaCutoff)
        discard;
    float alpha = m.alphaMode == ALPHA_BLEND ? s.albedo.a : 1.0;
    if (s.unlit) {
        outColor = vec4(s.albedo.rgb, alpha);
        return;
    }
    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 color = directLight(vWorldPos, vWorldPos - uShadowOrigin, s.geomN, s.N, V, s.diffuseAlbedo, s.f0, s.f90, s.roughness);
    color += ambientLight(s.N, V, s.diffuseAlbedo * (1.0 - s.f0) * s.ao, s.f0 * s.ao, uSkyAmbient, uGroundAmbient);
    outColor = vec4(color + s.emissive, alpha);
}
