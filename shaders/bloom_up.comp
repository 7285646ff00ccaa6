#version 450 core
// One step up the bloom chain (BloomPass): the level below, 3x3 tent filtered (weights 1 2 1 /
// 2 4 2 / 1 2 1 over 16) at its texel spacing, added to this level.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D uSource;
layout(rgba16f, binding = 0) uniform image2D uTarget;

void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uTarget);
    if (any(greaterThanEqual(p, size)))
        return;
    vec2 t = 1.0 / vec2(textureSize(uSource, 0));
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    vec3 s = 4.0 * textureLod(uSource, uv, 0.0).rgb;
    s += 2.0 * (textureLod(uSource, uv + vec2(t.x, 0), 0.0).rgb + textureLod(uSource, uv - vec2(t.x, 0), 0.0).rgb +
                textureLod(uSource, uv + vec2(0, t.y), 0.0).rgb + textureLod(uSource, uv - vec2(0, t.y), 0.0).rgb);
    s += textureLod(uSource, uv + t, 0.0).rgb + textureLod(uSource, uv - t, 0.0).rgb +
         textureLod(uSource, uv + vec2(t.x, -t.y), 0.0).rgb + textureLod(uSource, uv + vec2(-t.x, t.y), 0.0).rgb;
    imageStore(uTarget, p, vec4(imageLoad(uTarget, p).rgb + s / 16.0, 1.0));
}
