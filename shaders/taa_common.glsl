// What TAA's resolve and the temporal upscaler share (renderer/passes/TaaPass): the colour
// space the history is clipped in, and a guard that keeps NaN and Inf out of the history.
#ifndef LUCENT_TAA_COMMON_GLSL
#define LUCENT_TAA_COMMON_GLSL

vec3 toYCoCg(vec3 c)
{
    return vec3(0.25 * c.r + 0.5 * c.g + 0.25 * c.b, 0.5 * c.r - 0.5 * c.b, -0.25 * c.r + 0.5 * c.g - 0.25 * c.b);
}

vec3 fromYCoCg(vec3 c)
{
    return vec3(c.x + c.y - c.z, c.x + c.z, c.x - c.y - c.z);
}

vec3 finite(vec3 c)
{
    return any(isnan(c)) || any(isinf(c)) ? vec3(0.0) : max(c, vec3(0.0));
}

#endif
