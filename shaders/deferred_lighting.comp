#version 450 core
// The deferred renderer's lighting (renderer/passes/DeferredLightingPass): per pixel of the
// G-buffer, direct light from every punctual light with its shadows, the sky/ground ambient
// term unless VXGI adds indirect light afterwards, and emission, written over the sky colour
// the G-buffer pass cleared the HDR target to.
layout(local_size_x = 8, local_size_y = 8) in;

#include "shared/GpuTypes.h"
#include "brdf.glsl"
#include "lights.glsl"
#include "shadow.glsl"
#include "direct_light.glsl"
#include "octahedral.glsl"

layout(binding = 8) uniform sampler2D uDepth;
layout(binding = 9) uniform sampler2D uNormalRoughness;
layout(binding = 10) uniform sampler2D uDiffuseAo;
layout(binding = 11) uniform sampler2D uSpecular;
layout(binding = 12) uniform sampler2D uEmissive;
layout(binding = 13) uniform sampler2D uVelocityNormal;
layout(binding = 0, rgba16f) uniform writeonly image2D uColor;

// The inverse of viewProj times a translation to the camera (in double on the CPU): positions
// come out relative to the camera, small and precise however far the scene is from the origin.
uniform mat4 uInvViewProjRelative;
uniform vec3 uCameraPos;
uniform ivec2 uSize;
uniform vec3 uSkyAmbient;
uniform vec3 uGroundAmbient;
uniform int uAmbient; // 1: the sky/ground ambient term here; 0: VXGI adds indirect light later

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    float depth = texelFetch(uDepth, px, 0).r;
    if (depth >= 1.0)
        return; // sky: the clear colour stays
    vec4 emissive = texelFetch(uEmissive, px, 0);
    if (emissive.a == 0.0) { // unlit
        imageStore(uColor, px, vec4(emissive.rgb, 1.0));
        return;
    }
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 relative = uInvViewProjRelative * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    vec3 relativeP = relative.xyz / relative.w;
    vec3 P = uCameraPos + relativeP;
    vec4 nr = texelFetch(uNormalRoughness, px, 0);
    vec3 N = normalize(nr.xyz);
    vec3 geomN = decodeOctahedral(texelFetch(uVelocityNormal, px, 0).zw);
    vec4 diffuseAo = texelFetch(uDiffuseAo, px, 0);
    vec4 specular = texelFetch(uSpecular, px, 0);
    vec3 V = normalize(-relativeP);

    vec3 color = directLight(P, relativeP, geomN, N, V, diffuseAo.rgb, specular.rgb, specular.a, nr.w);
    if (uAmbient != 0)
        color += ambientLight(N, V, diffuseAo.rgb * (1.0 - specular.rgb) * diffuseAo.a, specular.rgb * diffuseAo.a,
                              uSkyAmbient, uGroundAmbient);
    imageStore(uColor, px, vec4(color + emissive.rgb, 1.0));
}
