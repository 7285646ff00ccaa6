#version 450 core
// Temporal anti-aliasing's last step (renderer/passes/TaaPass): the resolved image back into
// the HDR target, which bloom, tonemapping and readLinear() read (alpha 1 as everywhere else).
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 2) uniform sampler2D uResolved;
layout(binding = 0, rgba16f) uniform writeonly image2D uColor;
uniform ivec2 uSize;

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    imageStore(uColor, px, vec4(texelFetch(uResolved, px, 0).rgb, 1.0));
}
