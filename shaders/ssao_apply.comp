#version 450 core
// SSAO's blur and application (renderer/passes/SsaoPass): the raw estimate averaged over the
// 4x4 block around each pixel (one of each of ssao.comp's 16 spins, so the pattern cancels),
// weighting each neighbour by how near its distance to the camera is to this pixel's, so the
// occlusion of a near edge does not smear onto the far surface behind it. The result scales the
// G-buffer's occlusion channel, which only the ambient and indirect terms read: direct light
// and emission stay as they are.
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 2) uniform sampler2D uRawAo;
layout(binding = 0, rgba16f) uniform image2D uDiffuseAo; // (1 - metallic) * albedo, occlusion

uniform mat4 uInvViewProjRelative;
uniform ivec2 uSize;

float distanceToCamera(ivec2 px, float depth)
{
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 p = uInvViewProjRelative * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return length(p.xyz / p.w);
}

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    float depth = texelFetch(uDepth, px, 0).r;
    if (depth >= 1.0)
        return;
    float dist = distanceToCamera(px, depth);
    float sum = 0.0, total = 0.0;
    for (int y = -2; y < 2; ++y)
        for (int x = -2; x < 2; ++x) {
            ivec2 q = clamp(px + ivec2(x, y), ivec2(0), uSize - 1);
            float dq = texelFetch(uDepth, q, 0).r;
            if (dq >= 1.0)
                continue;
            float w = exp(-abs(distanceToCamera(q, dq) - dist) / (0.02 * dist + 1e-6));
            sum += w * texelFetch(uRawAo, q, 0).r;
            total += w;
        }
    float ao = total > 0.0 ? sum / total : 1.0;
    vec4 d = imageLoad(uDiffuseAo, px);
    imageStore(uDiffuseAo, px, vec4(d.rgb, d.a * ao));
}
