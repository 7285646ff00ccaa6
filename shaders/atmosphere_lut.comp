#version 450 core
// The atmosphere's sky (renderer/passes/AtmospherePass): single scattering of sunlight by air
// (Rayleigh) and haze (Mie) along each view direction from a viewer just above a planet of
// Earth's size, integrated by ray marching (Nishita's model, with Earth's published scattering
// coefficients and scale heights), into a small table over the directions: x the azimuth from
// the sun, y the elevation (denser near the horizon, where the colour changes fastest).
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0, rgba16f) uniform writeonly image2D uLut;
uniform vec3 uSunDir;        // towards the sun, y up
uniform vec3 uSunRadiance;   // the sun's irradiance the scattering starts from

const float kPlanet = 6360e3, kTop = 6420e3;
const vec3 kRayleigh = vec3(5.8e-6, 13.5e-6, 33.1e-6);
const float kRayleighHeight = 8e3;
const float kMie = 21e-6, kMieHeight = 1.2e3, kMieG = 0.76;
const int kViewSteps = 24, kLightSteps = 8;

// Distance along `d` from `o` to the sphere of radius r around the planet's centre (far hit).
float exitDistance(vec3 o, vec3 d, float r)
{
    float b = dot(o, d), c = dot(o, o) - r * r;
    float h = b * b - c;
    return h < 0.0 ? -1.0 : -b + sqrt(h);
}

// Whether the ray from o along d meets the planet.
bool hitsGround(vec3 o, vec3 d)
{
    float b = dot(o, d), c = dot(o, o) - kPlanet * kPlanet;
    return b < 0.0 && b * b - c > 0.0;
}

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

    vec3 o = vec3(0.0, kPlanet + 1.0, 0.0);
    float len = exitDistance(o, d, kTop);
    if (hitsGround(o, d))
        len = min(len, -dot(o, d) - sqrt(max(dot(o, d) * dot(o, d) - dot(o, o) + kPlanet * kPlanet, 0.0)));
    float step = len / float(kViewSteps);
    float mu = dot(d, uSunDir);
    float phaseR = 3.0 / (16.0 * 3.1415927) * (1.0 + mu * mu);
    float g2 = kMieG * kMieG;
    float phaseM = 3.0 / (8.0 * 3.1415927) * ((1.0 - g2) * (1.0 + mu * mu)) /
                   ((2.0 + g2) * pow(max(1.0 + g2 - 2.0 * kMieG * mu, 1e-4), 1.5));
    vec3 sumR = vec3(0.0), sumM = vec3(0.0);
    float depthR = 0.0, depthM = 0.0;
    for (int i = 0; i < kViewSteps; ++i) {
        vec3 p = o + d * (float(i) + 0.5) * step;
        float height = length(p) - kPlanet;
        float hr = exp(-height / kRayleighHeight) * step, hm = exp(-height / kMieHeight) * step;
        depthR += hr;
        depthM += hm;
        if (hitsGround(p, uSunDir))
            continue; // in the planet's shadow
        float lightLen = exitDistance(p, uSunDir, kTop), ls = lightLen / float(kLightSteps);
        float lr = 0.0, lm = 0.0;
        for (int j = 0; j < kLightSteps; ++j) {
            float h = length(p + uSunDir * (float(j) + 0.5) * ls) - kPlanet;
            lr += exp(-h / kRayleighHeight) * ls;
            lm += exp(-h / kMieHeight) * ls;
        }
        vec3 tau = kRayleigh * (depthR + lr) + 1.1 * kMie * (depthM + lm);
        vec3 attenuation = exp(-tau);
        sumR += attenuation * hr;
        sumM += attenuation * hm;
    }
    vec3 radiance = uSunRadiance * (sumR * kRayleigh * phaseR + sumM * kMie * phaseM);
    imageStore(uLut, texel, vec4(radiance, 1.0));
}
