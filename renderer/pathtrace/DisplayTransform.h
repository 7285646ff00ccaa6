#pragma once
// The rasterizer's display transform (shaders/tonemap.frag) on the CPU, for path-traced images
// written as PNG (FilmFile) and shown in the dock (widgets/PathTraceDisplay).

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

} // namespace lucent
