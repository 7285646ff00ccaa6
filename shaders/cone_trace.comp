#version 450 core
// VXGI's cones (renderer/passes/ConeTracePass), at render resolution or at 1/uScale of it: per
// traced pixel of the opaque G-buffer, six diffuse cones around the normal and one specular cone
// along the reflected view ray. It stores the light the cones bring (not yet multiplied by the
// surface's colours) with the distance to the camera; cone_composite.comp upsamples it.
layout(local_size_x = 8, local_size_y = 8) in;

#include "voxel_cone.glsl"

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uNormalRoughness; // xyz: shading normal, w: roughness
layout(binding = 4) uniform sampler2D uSpecular;        // rgb: f0, what specular light is multiplied by
layout(binding = 0, rgba16f) uniform writeonly image2D uDiffuseLight;  // rgb, a: distance (-1: sky)
layout(binding = 1, rgba16f) uniform writeonly image2D uSpecularLight; // rgb

uniform mat4 uInvViewProj;
uniform vec3 uCameraPos;
uniform ivec2 uSize;      // render resolution
uniform ivec2 uTraceSize; // traced resolution
uniform int uScale;       // render pixels per traced pixel along each axis

/// The world position of render pixel px (depth < 1).
vec3 worldPosition(ivec2 px, float depth)
{
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 world = uInvViewProj * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return world.xyz / world.w;
}

void main()
{
    ivec2 q = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(q, uTraceSize)))
        return;
    ivec2 px = min(q * uScale + uScale / 2, uSize - 1);
    float depth = texelFetch(uDepth, px, 0).r;
    if (depth >= 1.0) {
        imageStore(uDiffuseLight, q, vec4(0.0, 0.0, 0.0, -1.0));
        imageStore(uSpecularLight, q, vec4(0.0));
        return;
    }
    vec3 p = worldPosition(px, depth);
    vec4 nr = texelFetch(uNormalRoughness, px, 0);
    vec3 n = normalize(nr.xyz);
    vec3 specularColor = texelFetch(uSpecular, px, 0).rgb;
    // Start a voxel off the surface: its own voxels are opaque and would shadow every cone.
    vec3 origin = p + n * uVoxelSize;

    vec3 diffuse = diffuseCones(origin, n);
    vec3 specular = diffuse;
    float alpha = nr.w * nr.w;
    if (alpha < 0.5 && dot(specularColor, specularColor) > 0.0) {
        // A lobe narrower than the diffuse cones gets a cone of its own, as wide as GGX's alpha.
        vec3 v = normalize(uCameraPos - p);
        vec3 r = reflect(-v, n);
        specular = traceCone(origin, r, max(alpha, 0.02), n).rgb;
    }
    imageStore(uDiffuseLight, q, vec4(diffuse, distance(p, uCameraPos)));
    imageStore(uSpecularLight, q, vec4(specular, 0.0));
}
