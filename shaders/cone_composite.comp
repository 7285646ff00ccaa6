#version 450 core
// VXGI's indirect light at render resolution (renderer/passes/ConeTracePass): the cone light
// traced at 1/uScale resolution, upsampled by the four nearest traced pixels weighted
// bilinearly and by how alike their surface is (distance to the camera, normal), so light does
// not bleed across edges; multiplied by this pixel's own diffuse and specular colours and added
// to the lit HDR image in place of the sky ambient term.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uNormalRoughness;
layout(binding = 3) uniform sampler2D uDiffuseAo; // (1 - metallic) * albedo, occlusion
layout(binding = 4) uniform sampler2D uSpecular;  // f0, f90
layout(binding = 5) uniform sampler2D uDiffuseLight;  // traced: rgb, a: distance (-1: sky)
layout(binding = 6) uniform sampler2D uSpecularLight; // traced: rgb
layout(binding = 0, rgba16f) uniform image2D uColor;              // the lit HDR image, added to
layout(binding = 1, rgba16f) uniform writeonly image2D uIndirect; // the indirect term alone

uniform mat4 uInvViewProj;
uniform vec3 uCameraPos;
uniform ivec2 uSize;
uniform ivec2 uTraceSize;
uniform int uScale;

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
    float dist = distance(world.xyz / world.w, uCameraPos);
    vec3 n = normalize(texelFetch(uNormalRoughness, px, 0).xyz);

    // Traced pixel q sits at render pixel q * uScale + uScale / 2.
    vec2 g = (vec2(px) - float(uScale / 2)) / float(uScale);
    ivec2 q0 = ivec2(floor(g));
    vec2 f = g - vec2(q0);
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    float total = 0.0, best = -1.0;
    vec3 bestDiffuse = vec3(0.0), bestSpecular = vec3(0.0);
    for (int i = 0; i < 4; ++i) {
        ivec2 o = ivec2(i & 1, i >> 1);
        ivec2 q = clamp(q0 + o, ivec2(0), uTraceSize - 1);
        vec4 d = texelFetch(uDiffuseLight, q, 0);
        if (d.a < 0.0)
            continue; // sky
        ivec2 source = min(q * uScale + uScale / 2, uSize - 1);
        vec3 nq = normalize(texelFetch(uNormalRoughness, source, 0).xyz);
        float bilinear = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
        float alike = exp(-abs(d.a - dist) / (0.02 * dist + 1e-6)) * pow(max(dot(nq, n), 0.0), 16.0);
        // A little weight beyond the bilinear footprint, so that an edge pixel whose bilinear
        // neighbours all differ still finds the alike one.
        float w = (bilinear + (uScale > 1 ? 1e-3 : 0.0)) * alike;
        vec3 s = texelFetch(uSpecularLight, q, 0).rgb;
        diffuse += w * d.rgb;
        specular += w * s;
        total += w;
        if (alike > best) {
            best = alike;
            bestDiffuse = d.rgb;
            bestSpecular = s;
        }
    }
    // No alike neighbour (a surface smaller than a traced pixel): the most alike one.
    if (total > 1e-4) {
        diffuse /= total;
        specular /= total;
    } else {
        diffuse = bestDiffuse;
        specular = bestSpecular;
    }
    vec4 diffuseAo = texelFetch(uDiffuseAo, px, 0);
    vec3 f0 = texelFetch(uSpecular, px, 0).rgb;
    vec3 indirect = (diffuseAo.rgb * (1.0 - f0) * diffuse + f0 * specular) * diffuseAo.a;
    imageStore(uIndirect, px, vec4(indirect, 1.0));
    vec4 c = imageLoad(uColor, px);
    imageStore(uColor, px, vec4(c.rgb + indirect, c.a));
}
