#version 450 core
// Forward PBR shading of the blended surfaces (renderer/passes/ForwardPass), drawn back to front
// over the deferred image: direct light, the sky/ground ambient term and emission, with alpha.
// With OIT defined (OitPass) the same shading goes into the pixel's layers (oit_gather.glsl)
// instead of the target, in any draw order.
#ifdef OIT
// Tested before the shader runs: a fragment behind the opaque surfaces must not reach the
// layers (what a shader wrote to a buffer stays, whatever a late depth test says).
layout(early_fragment_tests) in;
#endif
#include "material.glsl"
#include "brdf.glsl"
#include "lights.glsl"
#include "shadow.glsl"
#include "direct_light.glsl"
#include "surface.glsl"

uniform vec3 uCameraPos;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;

#ifdef OIT
#include "oit_gather.glsl"
void emit(vec4 color)
{
    if (color.a > 0.0) // a fragment of alpha 0 changes nothing: it takes no layer
        oitStore(color);
}
#else
layout(location = 0) out vec4 outColor;
void emit(vec4 color) { outColor = color; }
#endif

void main()
{
    GpuMaterial m = currentMaterial();
#ifdef OIT
    if (uOitPhase == 0) {
        // The alpha phase 1 will shade with (surfaceParams' albedo is baseColor), so both
        // phases agree on which fragments take part.
        if ((m.alphaMode == ALPHA_BLEND ? baseColor(m).a : 1.0) > 0.0)
            oitInsert();
        return;
    }
#endif
    SurfaceParams s = surfaceParams(m);
    if (m.alphaMode == ALPHA_MASK && s.albedo.a < m.alphaCutoff)
        discard;
    float alpha = m.alphaMode == ALPHA_BLEND ? s.albedo.a : 1.0;
    if (s.unlit) {
        emit(vec4(s.albedo.rgb, alpha));
        return;
    }
    vec3 V = normalize(uCameraPos - vWorldPos);
    vec3 color = directLight(vWorldPos, vWorldPos - uShadowOrigin, s.geomN, s.N, V, s.diffuseAlbedo, s.f0, s.f90, s.roughness);
    color += ambientLight(s.N, V, s.diffuseAlbedo * (1.0 - s.f0) * s.ao, s.f0 * s.ao, uSkyAmbient, uGroundAmbient);
    emit(vec4(color + s.emissive, alpha));
}
