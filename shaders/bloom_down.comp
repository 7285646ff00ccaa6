#version 450 core
// One step down the bloom chain (BloomPass): Jimenez's 13-tap filter, five overlapping 2x2 boxes
// (the centre one weighted 0.5, the four corner ones 0.125 each), read through bilinear taps at
// the source's texel spacing. The first step thresholds the HDR image with a soft knee and
// weights each box by 1 / (1 + luminance) (Karis), so a lone very bright pixel adds little more
// than its neighbours do.
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 0) uniform sampler2D uSource;
layout(rgba16f, binding = 0) writeonly uniform image2D uTarget;
uniform int uFirst;
uniform float uThreshold;

vec3 tap(vec2 uv)
{
    vec3 c = textureLod(uSource, uv, 0.0).rgb;
    // NaN, infinity or a negative value from a bad input blooms nothing.
    if (any(isnan(c)) || any(isinf(c)))
        return vec3(0.0);
    c = max(c, vec3(0.0));
    if (uFirst != 0) {
        // Soft threshold: a quadratic knee of half the threshold either side of it.
        float knee = 0.5 * uThreshold;
        float brightness = max(c.r, max(c.g, c.b));
        float soft = clamp(brightness - uThreshold + knee, 0.0, 2.0 * knee);
        soft = soft * soft / (4.0 * knee + 1e-5);
        c *= max(soft, brightness - uThreshold) / max(brightness, 1e-5);
        c = min(c, vec3(6e4)); // within half-float range
    }
    return c;
}

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

vec3 box(vec3 a, vec3 b, vec3 c, vec3 d, float weight)
{
    vec3 mean = 0.25 * (a + b + c + d);
    return uFirst != 0 ? mean * weight / (1.0 + luminance(mean)) : mean * weight;
}

void main()
{
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(uTarget);
    if (any(greaterThanEqual(p, size)))
        return;
    vec2 t = 1.0 / vec2(textureSize(uSource, 0));
    vec2 uv = (vec2(p) + 0.5) / vec2(size);
    vec3 a = tap(uv + t * vec2(-2, 2)), b = tap(uv + t * vec2(0, 2)), c = tap(uv + t * vec2(2, 2));
    vec3 d = tap(uv + t * vec2(-2, 0)), e = tap(uv), f = tap(uv + t * vec2(2, 0));
    vec3 g = tap(uv + t * vec2(-2, -2)), h = tap(uv + t * vec2(0, -2)), i = tap(uv + t * vec2(2, -2));
    vec3 j = tap(uv + t * vec2(-1, 1)), k = tap(uv + t * vec2(1, 1));
    vec3 l = tap(uv + t * vec2(-1, -1)), m = tap(uv + t * vec2(1, -1));
    vec3 sum = box(j, k, l, m, 0.5) + box(a, b, d, e, 0.125) + box(b, c, e, f, 0.125) + box(d, e, g, h, 0.125) +
               box(e, f, h, i, 0.125);
    if (uFirst != 0) {
        // The Karis weights do not sum to 1: divide by them so a flat area keeps its level.
        float wsum = 0.5 / (1.0 + luminance(0.25 * (j + k + l + m))) + 0.125 / (1.0 + luminance(0.25 * (a + b + d + e))) +
                     0.125 / (1.0 + luminance(0.25 * (b + c + e + f))) + 0.125 / (1.0 + luminance(0.25 * (d + e + g + h))) +
                     0.125 / (1.0 + luminance(0.25 * (e + f + h + i)));
        sum /= wsum;
    }
    imageStore(uTarget, p, vec4(sum, 1.0));
}
