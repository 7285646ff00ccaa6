#version 450 core
// Exposure, ACES filmic curve (Narkowicz's fit) and the sRGB transfer function.
layout(binding = 0) uniform sampler2D uHdr;
uniform float uExposure;
layout(binding = 1) uniform sampler2D uBloom; // BloomPass's result, half size; unread at strength 0
uniform float uBloomStrength;
in vec2 vUv;
layout(location = 0) out vec4 outColor;

vec3 acesFitted(vec3 x)
{
    const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
    return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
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
    outColor = vec4(linearToSrgb(acesFitted(max(hdr, 0.0))), 1.0);
}
