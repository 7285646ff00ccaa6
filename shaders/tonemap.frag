#version 450 core
// Exposure, then one of two display transforms: Narkowicz's fit of the ACES filmic curve with
// the sRGB transfer function, or Sobotka's AgX (its inset and outset matrices and log2 range,
// with Wrensch's polynomial fit of its sigmoid), whose output is already display-encoded.
layout(binding = 0) uniform sampler2D uHdr;
uniform float uExposure;
layout(binding = 1) uniform sampler2D uBloom; // BloomPass's result, half size; unread at strength 0
uniform float uBloomStrength;
uniform int uTonemapper; // 0 ACES, 1 AgX (Tonemapper in renderer/RenderSettings.h)
in vec2 vUv;
layout(location = 0) out vec4 outColor;

vec3 acesFitted(vec3 x)
{
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

// AgX: the colour pulled a little towards the achromatic axis (inset), taken to a log2 range of
// 16.5 stops around mid grey, through the sigmoid, and pushed back out (outset). Bright
// saturated colours run to white instead of clipping to a hue-shifted primary.
vec3 agx(vec3 linear)
{
    const mat3 inset = mat3(0.842479062253094, 0.0423282422610123, 0.0423756549057051,
                            0.0784335999999992, 0.878468636469772, 0.0784336,
                            0.0792237451477643, 0.0791661274605434, 0.879142973793104);
    const mat3 outset = mat3(1.19687900512017, -0.0528968517574562, -0.0529716355144438,
                             -0.0980208811401368, 1.15190312990417, -0.0980434501171241,
                             -0.0990297440797205, -0.0989611768448433, 1.15107367264116);
    const float minEv = -12.47393, maxEv = 4.026069;
    vec3 x = clamp((log2(max(inset * linear, 1e-10)) - minEv) / (maxEv - minEv), 0.0, 1.0);
    vec3 x2 = x * x, x4 = x2 * x2;
    vec3 curve = 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
    return clamp(outset * curve, 0.0, 1.0);
}

vec3 linearToSrgb(vec3 c)
{
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main()
{
    vec3 hdr = texture(uHdr, vUv).rgb;
    if (uBloomStrength > 0.0)
        hdr += uBloomStrength * texture(uBloom, vUv).rgb;
    hdr *= uExposure;
    // NaN or Inf from a bad input must not spread through the image: show it black.
    if (any(isnan(hdr)) || any(isinf(hdr)))
        hdr = vec3(0.0);
    hdr = max(hdr, 0.0);
    outColor = vec4(uTonemapper == 1 ? agx(hdr) : linearToSrgb(acesFitted(hdr)), 1.0);
}
