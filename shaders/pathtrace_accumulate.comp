#version 450
// Wavefront path tracer, last stage: each pixel's finished sample into the film sums.
layout(local_size_x = 64) in;

#include "pathtrace_state.glsl"

uniform int pixelCount;

void main()
{
    uint pixel = gl_GlobalInvocationID.x;
    if (pixel >= uint(pixelCount))
        return;
    PathState s = paths[pixel];
    film[3u * pixel] += vec4(max(s.radiance.rgb, vec3(0.0)), 0.0);
    film[3u * pixel + 1u] += s.albedo;
    film[3u * pixel + 2u] += vec4(s.normal.xyz, 0.0);
}
