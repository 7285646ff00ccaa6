#pragma once
// The rasterizer's display transform (shaders/tonemap.frag) on the CPU, for path-traced images
// written as PNG (FilmFile) and shown in the dock (widgets/PathTraceDisplay).

#include "RenderSettings.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace lucent {

/// Narkowicz's fit of the ACES filmic curve, clamped to [0, 1].
inline float acesFitted(float x)
{
    const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
    return std::clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0f, 1.0f);
}

/// The sRGB transfer function, linear [0, 1] to encoded [0, 1].
inline float linearToSrgb(float c)
{
    return c < 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// Linear radiance to an encoded display value; NaN and infinity show black (never spread).
inline float displayValue(float linear, float exposure)
{
    const float v = linear * exposure;
    return std::isfinite(v) ? linearToSrgb(acesFitted(std::max(v, 0.0f))) : 0.0f;
}

/// Sobotka's AgX (inset, log2 over 16.5 stops, Wrensch's polynomial sigmoid, outset): linear
/// radiance to display-encoded [0, 1], as shaders/tonemap.frag does. Works on the colour, not
/// per channel: a bright saturated colour runs to white.
inline glm::vec3 agxDisplay(glm::vec3 linear)
{
    const glm::mat3 inset(0.842479062253094f, 0.0423282422610123f, 0.0423756549057051f, 0.0784335999999992f,
                          0.878468636469772f, 0.0784336f, 0.0792237451477643f, 0.0791661274605434f, 0.879142973793104f);
    const glm::mat3 outset(1.19687900512017f, -0.0528968517574562f, -0.0529716355144438f, -0.0980208811401368f,
                           1.15190312990417f, -0.0980434501171241f, -0.0990297440797205f, -0.0989611768448433f,
                           1.15107367264116f);
    const float minEv = -12.47393f, maxEv = 4.026069f;
    const glm::vec3 in = inset * linear;
    glm::vec3 curve;
    for (int i = 0; i < 3; ++i) {
        const float x = std::clamp((std::log2(std::max(in[i], 1e-10f)) - minEv) / (maxEv - minEv), 0.0f, 1.0f);
        const float x2 = x * x, x4 = x2 * x2;
        curve[i] = 15.5f * x4 * x2 - 40.14f * x4 * x + 31.96f * x4 - 6.868f * x2 * x + 0.4298f * x2 + 0.1191f * x - 0.00232f;
    }
    const glm::vec3 out = outset * curve;
    return glm::clamp(out, glm::vec3(0.0f), glm::vec3(1.0f));
}

/// The whole display transform of a colour with either tonemapper; NaN or infinity in any
/// channel shows black, as the shader does.
inline glm::vec3 displayColor(glm::vec3 linear, float exposure, Tonemapper tonemapper)
{
    const glm::vec3 v = linear * exposure;
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        return glm::vec3(0.0f);
    if (tonemapper == Tonemapper::Agx)
        return agxDisplay(glm::max(v, glm::vec3(0.0f)));
    return {displayValue(v.x, 1.0f), displayValue(v.y, 1.0f), displayValue(v.z, 1.0f)};
}

} // namespace lucent
