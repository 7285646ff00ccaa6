#version 450
// Wavefront path tracer, last stage: each pixel's finished sample into the film sums.
layout(local_size_x = 64) in;

#include "pathtrace_state.glsl"
#include "shared/Sampling.h"

uniform int pixelCount;

void main()
{
    uint pixel = gl_GlobalInvocationID.x;
    if (pixel >= uint(pixelCount))
        return;
    PathState s = paths[pixel];
    film[FILM_VEC4S * pixel] += vec4(max(s.radiance.rgb, vec3(0.0)), 0.0);
    film[FILM_VEC4S * pixel + 1u] += s.albedo;
    film[FILM_VEC4S * pixel + 2u] += vec4(s.normal.xyz, 0.0);
    // w: the sample's luminance squared (Film::luminanceVarianceImage).
    vec3 radiance = max(s.radiance.rgb, vec3(0.0));
    float l = luminance(radiance);
    film[FILM_VEC4S * pixel + 3u] += vec4(max(s.emission.rgb, vec3(0.0)), l * l);
}
