#version 450 core
// The atmosphere's sky (renderer/passes/AtmospherePass): single scattering of sunlight by air
// (Rayleigh) and haze (Mie) along each view direction from a viewer just above a planet of
// Earth's size, integrated by ray marching (Nishita's model, with Earth's published scattering
// coefficients and scale heights), into a small table over the directions: x the azimuth from
// the sun, y the elevation (denser near the horizon, where the colour changes fastest). The
// integral is shared/Atmosphere.h's, which the CPU's environment map evaluates too.
#include "shared/Atmosphere.h"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0, rgba16f) uniform writeonly image2D uLut;
uniform vec3 uSunDir;        // towards the sun, y up
uniform vec3 uSunRadiance;   // the sun's irradiance the scattering starts from

vec3 direction(ivec2 texel, ivec2 size)
{
    vec2 f = (vec2(texel) + 0.5) / vec2(size);
    float azimuth = f.x * 6.2831853;
    // y in [0, 1] -> elevation in [-pi/2, pi/2], squeezed towards the horizon.
    float e = f.y * 2.0 - 1.0;
    float elevation = sign(e) * e * e * 1.5707963;
    return vec3(cos(elevation) * cos(azimuth), sin(elevation), cos(elevation) * sin(azimuth));
}

void main()
{
    ivec2 size = imageSize(uLut);
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, size)))
        return;
    // The table's azimuth 0 faces the sun: turn the direction into the sun's frame.
    vec3 local = direction(texel, size);
    vec3 sunFlat = normalize(vec3(uSunDir.x, 0.0, uSunDir.z) + vec3(1e-6, 0.0, 0.0));
    vec3 side = vec3(-sunFlat.z, 0.0, sunFlat.x);
    vec3 d = normalize(local.x * sunFlat + local.y * vec3(0.0, 1.0, 0.0) + local.z * side);

    vec3 radiance = atmosphereRadiance(d, uSunDir, uSunRadiance);
    imageStore(uLut, texel, vec4(radiance, 1.0));
}
