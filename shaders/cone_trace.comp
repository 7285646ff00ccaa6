#version 450 core
// VXGI's indirect light at render resolution (renderer/passes/ConeTracePass): per pixel of the
// opaque G-buffer, diffuse cones around the normal and one specular cone along the reflected
// view ray, added to the lit HDR image in place of the sky ambient term.
layout(local_size_x = 8, local_size_y = 8) in;

#include "voxel_cone.glsl"

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uNormalRoughness; // xyz: shading normal, w: roughness
layout(binding = 3) uniform sampler2D uDiffuseColor;    // rgb: what diffuse light is multiplied by
layout(binding = 4) uniform sampler2D uSpecularColor;   // rgb: what specular light is multiplied by
layout(binding = 0, rgba16f) uniform image2D uColor;           // the lit HDR image, read and added to
layout(binding = 1, rgba16f) uniform writeonly image2D uIndirect; // the indirect term alone

uniform mat4 uInvViewProj;
uniform vec3 uCameraPos;
uniform ivec2 uSize;

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    float depth = texelFetch(uDepth, px, 0).r;
    if (depth >= 1.0) {
        imageStore(uIndirect, px, vec4(0.0));
        return;
    }
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 world = uInvViewProj * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    vec3 p = world.xyz / world.w;
    vec4 nr = texelFetch(uNormalRoughness, px, 0);
    vec3 n = normalize(nr.xyz);
    vec3 diffuseColor = texelFetch(uDiffuseColor, px, 0).rgb;
    vec3 specularColor = texelFetch(uSpecularColor, px, 0).rgb;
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
    vec3 indirect = diffuseColor * diffuse + specularColor * specular;
    imageStore(uIndirect, px, vec4(indirect, 1.0));
    vec4 c = imageLoad(uColor, px);
    imageStore(uColor, px, vec4(c.rgb + indirect, c.a));
}
