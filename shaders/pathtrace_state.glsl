// The wavefront path tracer's per-pixel state, ray queues and film (GpuPathTracer): every pixel
// owns one path per pass, so its state and film entries are written by one invocation at a time.
#ifndef LUCENT_PATHTRACE_STATE_GLSL
#define LUCENT_PATHTRACE_STATE_GLSL

struct PathState
{
    vec4 origin;     // w: the previous BSDF sample's pdf
    vec4 direction;  // w: 1 while the previous vertex was a delta (the camera ray)
    vec4 throughput; // w: depth (bounces so far)
    vec4 passed;     // x: transparent surfaces passed (yzw unused)
    vec4 radiance;   // this pass's sum; w: 1 once the path has ended
    vec4 albedo;     // first hit; w: its distance
    vec4 normal;     // first hit's shading normal
    vec4 medium;     // rgb: the attenuation coefficient where the ray travels (shared/Medium.h)
    vec4 outerMedium; // rgb: the one it returns to on leaving that medium
    vec4 emission;   // rgb: the directly seen emission within this pass's radiance
};
layout(std430, binding = 12) buffer Paths { PathState paths[]; };
// Two headers (dispatch x, y, z, count) for the two ray queues, then the queues (pixel indices).
layout(std430, binding = 13) buffer Queues { uint queues[]; };
// Per pixel (FILM_VEC4S entries): the sums of radiance (w: heat nodes), albedo (w: depth),
// normal (w: heat triangles) and directly seen emission (w: luminance squared) over the passes; the heat is added by
// the first bounce's counting variant.
#define FILM_VEC4S 4u
layout(std430, binding = 14) buffer FilmSums { vec4 film[]; };
// The Blackman-Harris inverse CDF (filterTableSize + 1 offsets in pixels).
layout(std430, binding = 15) readonly buffer FilterTable { float filterInverse[]; };

#define QUEUE_HEADER_WORDS 8u

#endif
