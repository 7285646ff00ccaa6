// Single scattering of sunlight by air (Rayleigh) and haze (Mie) along a view direction from a
// viewer just above a planet of Earth's size, integrated by ray marching (Nishita's model, with
// Earth's published scattering coefficients and scale heights). Shared by the raster sky's table
// (atmosphere_lut.comp) and the CPU's environment map for the path tracer and the ambient term
// (renderer/scene/AtmosphereSky), so both see the same sky.
#ifndef LUCENT_ATMOSPHERE_H
#define LUCENT_ATMOSPHERE_H
#include "Prelude.h"

SHARED_BEGIN

#define ATMOSPHERE_PLANET 6360e3f
#define ATMOSPHERE_TOP 6420e3f
#define ATMOSPHERE_RAYLEIGH vec3(5.8e-6f, 13.5e-6f, 33.1e-6f)
#define ATMOSPHERE_RAYLEIGH_HEIGHT 8e3f
#define ATMOSPHERE_MIE 21e-6f
#define ATMOSPHERE_MIE_HEIGHT 1.2e3f
#define ATMOSPHERE_MIE_G 0.76f
#define ATMOSPHERE_VIEW_STEPS 24
#define ATMOSPHERE_LIGHT_STEPS 8

/// Distance along `d` from `o` to the sphere of radius r around the planet's centre (far hit).
FN float atmosphereExit(vec3 o, vec3 d, float r)
{
    float b = dot(o, d), c = dot(o, o) - r * r;
    float h = b * b - c;
    return h < 0.0f ? -1.0f : -b + sqrt(h);
}

/// Whether the ray from o along d meets the planet.
FN bool atmosphereHitsGround(vec3 o, vec3 d)
{
    float b = dot(o, d), c = dot(o, o) - ATMOSPHERE_PLANET * ATMOSPHERE_PLANET;
    return b < 0.0f && b * b - c > 0.0f;
}

/// Radiance scattered towards the viewer from unit direction d (y up), the sun towards sunDir
/// with irradiance sunRadiance. Below the horizon the march stops at the ground.
FN vec3 atmosphereRadiance(vec3 d, vec3 sunDir, vec3 sunRadiance)
{
    vec3 o = vec3(0.0f, ATMOSPHERE_PLANET + 1.0f, 0.0f);
    float len = atmosphereExit(o, d, ATMOSPHERE_TOP);
    if (atmosphereHitsGround(o, d))
        len = min(len, -dot(o, d) - sqrt(max(dot(o, d) * dot(o, d) - dot(o, o) + ATMOSPHERE_PLANET * ATMOSPHERE_PLANET, 0.0f)));
    float stepLength = len / float(ATMOSPHERE_VIEW_STEPS);
    float mu = dot(d, sunDir);
    float phaseR = 3.0f / (16.0f * 3.1415927f) * (1.0f + mu * mu);
    float g = ATMOSPHERE_MIE_G, g2 = g * g;
    float phaseM = 3.0f / (8.0f * 3.1415927f) * ((1.0f - g2) * (1.0f + mu * mu)) /
                   ((2.0f + g2) * pow(max(1.0f + g2 - 2.0f * g * mu, 1e-4f), 1.5f));
    vec3 sumR = vec3(0.0f), sumM = vec3(0.0f);
    float depthR = 0.0f, depthM = 0.0f;
    for (int i = 0; i < ATMOSPHERE_VIEW_STEPS; ++i) {
        vec3 p = o + d * ((float(i) + 0.5f) * stepLength);
        float height = length(p) - ATMOSPHERE_PLANET;
        float hr = exp(-height / ATMOSPHERE_RAYLEIGH_HEIGHT) * stepLength, hm = exp(-height / ATMOSPHERE_MIE_HEIGHT) * stepLength;
        depthR += hr;
        depthM += hm;
        if (atmosphereHitsGround(p, sunDir))
            continue; // in the planet's shadow
        float lightLen = atmosphereExit(p, sunDir, ATMOSPHERE_TOP), ls = lightLen / float(ATMOSPHERE_LIGHT_STEPS);
        float lr = 0.0f, lm = 0.0f;
        for (int j = 0; j < ATMOSPHERE_LIGHT_STEPS; ++j) {
            float h = length(p + sunDir * ((float(j) + 0.5f) * ls)) - ATMOSPHERE_PLANET;
            lr += exp(-h / ATMOSPHERE_RAYLEIGH_HEIGHT) * ls;
            lm += exp(-h / ATMOSPHERE_MIE_HEIGHT) * ls;
        }
        vec3 tau = ATMOSPHERE_RAYLEIGH * (depthR + lr) + 1.1f * ATMOSPHERE_MIE * (depthM + lm);
        vec3 attenuation = exp(-tau);
        sumR += attenuation * hr;
        sumM += attenuation * hm;
    }
    return sunRadiance * (sumR * ATMOSPHERE_RAYLEIGH * phaseR + sumM * ATMOSPHERE_MIE * phaseM);
}

SHARED_END

#endif
