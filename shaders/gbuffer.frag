#version 450 core
// The G-buffer of the deferred renderer (renderer/passes/GbufferPass): what the lighting pass,
// VXGI's cones and the temporal passes need of every opaque or alpha-masked surface.
#include "material.glsl"
#include "surface.glsl"
#include "octahedral.glsl"

in vec4 vClip;
in vec4 vPrevClip;

layout(location = 1) out vec4 outNormalRoughness; // shading normal, roughness
layout(location = 2) out vec4 outDiffuseAo;       // (1 - metallic) * albedo, occlusion
layout(location = 3) out vec4 outSpecular;        // f0, f90
layout(location = 4) out vec4 outEmissive;        // emission (unlit: the colour), 1 lit / 0 unlit
layout(location = 5) out vec4 outVelocityNormal;  // screen motion since last frame (uv units), geometric normal (octahedral)

void main()
{
    GpuMaterial m = currentMaterial();
    SurfaceParams s = surfaceParams(m);
    if (m.alphaMode == ALPHA_MASK && s.albedo.a < m.alphaCutoff)
        discard;
    vec2 velocity = (vClip.xy / vClip.w - vPrevClip.xy / vPrevClip.w) * 0.5;
    outVelocityNormal = vec4(velocity, encodeOctahedral(s.geomN));
    if (s.unlit) {
        outNormalRoughness = vec4(s.geomN, 1.0);
        outDiffuseAo = vec4(0.0);
        outSpecular = vec4(0.0);
        outEmissive = vec4(s.albedo.rgb, 0.0);
        return;
    }
    outNormalRoughness = vec4(s.N, s.roughness);
    outDiffuseAo = vec4(s.diffuseAlbedo, s.ao);
    outSpecular = vec4(s.f0, s.f90);
    outEmissive = vec4(s.emissive, 1.0);
}
