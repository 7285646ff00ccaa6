#version 450 core
// Ray-marched volumetric light (renderer/passes/VolumetricPass): a uniform fog between the
// camera and each pixel's surface (or uMaxDistance for the sky), marched in 24 steps whose start
// is dithered per pixel (interleaved gradient noise; TAA averages the noise). Each step adds the
// sunlight the fog scatters towards the camera (Henyey-Greenstein phase, the sun's shadow map
// looked up once per step, so the beams have shadows) and the sky's light (isotropic, unshadowed),
// both attenuated by the fog before it; the pixel's own colour is attenuated by the fog in front
// of it (Beer-Lambert). Point and spot lights light it too, each step by its inverse-square
// falloff, spot cone and range window (lights.glsl) through its shadow cube where it has one
// (ShadowCubePass), with the same phase function about the direction to the light.
layout(local_size_x = 8, local_size_y = 8) in;

#include "shared/GpuTypes.h"
#include "lights.glsl"
#include "shadow.glsl"

layout(binding = 1) uniform sampler2D uDepth;
layout(binding = 0, rgba16f) uniform image2D uColor;

uniform mat4 uInvViewProjRelative;
uniform ivec2 uSize;
uniform float uDensity;    // extinction per world unit (scattering only: albedo 1)
uniform float uAnisotropy; // Henyey-Greenstein g
uniform float uMaxDistance;
uniform vec3 uSunDir;      // towards the sun
uniform vec3 uSunIrradiance; // 0 when there is no directional light
uniform int uSunShadowed;  // 1: uShadowMap holds the sun's shadows (uShadowViewProjRelative: relative to the camera)
uniform vec3 uSkyAmbient;
uniform vec3 uCameraPos;   // world position of the camera: the lights' positions are world ones

const int kSteps = 24;

float sunVisibility(vec3 relativePos)
{
    if (uSunShadowed == 0)
        return 1.0;
    vec4 p = uShadowViewProjRelative * vec4(relativePos, 1.0);
    vec3 uvz = p.xyz / p.w * 0.5 + 0.5;
    if (any(lessThan(uvz.xy, vec2(0.0))) || any(greaterThan(uvz.xy, vec2(1.0))) || uvz.z > 1.0)
        return 1.0;
    return texture(uShadowMap, vec3(uvz.xy, uvz.z - 0.001));
}

float henyeyGreenstein(float cosTheta)
{
    float g = uAnisotropy, g2 = g * g;
    return (1.0 - g2) / (4.0 * 3.1415927 * pow(max(1.0 + g2 - 2.0 * g * cosTheta, 1e-4), 1.5));
}

// What the point and spot lights scatter towards the camera at x (relative to the camera), per
// unit of fog: each light's irradiance there times the phase of its direction against `dir`.
vec3 punctualInScattering(vec3 x, vec3 dir)
{
    vec3 sum = vec3(0.0);
    vec3 world = x + uCameraPos;
    for (int l = 0; l < uLightCount; ++l) {
        GpuLight light = lights[l];
        if (int(light.positionType.w) == LIGHT_DIRECTIONAL)
            continue;
        vec3 L;
        vec3 irradiance = incidentLight(light, world, L);
        if (max(irradiance.r, max(irradiance.g, irradiance.b)) <= 0.0)
            continue;
        // Light travels along -L to x, then towards the camera along -dir: the scattering angle's
        // cosine is dot(-L, -dir), as the sun's is dot(uSunDir, dir).
        sum += irradiance * henyeyGreenstein(dot(dir, L)) * pointShadow(l, world, vec3(0.0), light.positionType.xyz);
    }
    return sum;
}

void main()
{
    ivec2 px = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(px, uSize)))
        return;
    float depth = texelFetch(uDepth, px, 0).r;
    vec2 ndc = (vec2(px) + 0.5) / vec2(uSize) * 2.0 - 1.0;
    vec4 p = uInvViewProjRelative * vec4(ndc, depth >= 1.0 ? 0.0 : depth * 2.0 - 1.0, 1.0);
    vec3 toPoint = p.xyz / p.w;
    vec3 dir = normalize(toPoint);
    float length = depth >= 1.0 ? uMaxDistance : min(distance(vec3(0.0), toPoint), uMaxDistance);
    float dt = length / float(kSteps);
    float dither = fract(52.9829189 * fract(dot(vec2(px), vec2(0.06711056, 0.00583715))));
    float phase = henyeyGreenstein(dot(dir, uSunDir));
    vec3 inScattered = vec3(0.0);
    float stepTransmittance = exp(-uDensity * dt);
    float transmittance = 1.0;
    for (int i = 0; i < kSteps; ++i) {
        vec3 x = dir * ((float(i) + dither) * dt);
        vec3 light = uSunIrradiance * phase * sunVisibility(x) + uSkyAmbient + punctualInScattering(x, dir);
        // The step's own scattering integrated exactly over its length: (1 - e^-sigma dt).
        inScattered += transmittance * light * (1.0 - stepTransmittance);
        transmittance *= stepTransmittance;
    }
    vec4 c = imageLoad(uColor, px);
    vec3 result = c.rgb * transmittance + inScattered;
    if (any(isnan(result)) || any(isinf(result)))
        result = c.rgb;
    imageStore(uColor, px, vec4(result, c.a));
}
