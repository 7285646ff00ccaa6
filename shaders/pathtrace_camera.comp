#version 450
// Wavefront path tracer, stage 1: one camera ray per pixel (CpuPathTracer::tracePixel's camera
// part), every path queued in the first ray queue.
#include "shared/Sampling.h"

layout(local_size_x = 64) in;

#include "pathtrace_state.glsl"

uniform int width;
uniform int height;
uniform int pass;
uniform int seed;
uniform int boxFilter;
uniform int filterTableSize;
uniform mat4 cameraToWorld;
uniform int orthographic;
uniform float ymag;
uniform float tanHalfFov;
uniform float apertureRadius;
uniform float focusDistance;

float sampleFilter(float u)
{
    if (boxFilter != 0)
        return u - 0.5;
    float x = u * float(filterTableSize);
    int k = min(int(x), filterTableSize - 1);
    return mix(filterInverse[k], filterInverse[k + 1], x - float(k));
}

void main()
{
    uint pixel = gl_GlobalInvocationID.x;
    if (pixel >= uint(width * height))
        return;
    int x = int(pixel % uint(width)), y = int(pixel / uint(width));
    vec2 filterU = stratified2D(uint(pass), sampleKey(pixel, PT_CAMERA_BOUNCE, PT_PAIR_FILTER, uint(seed)));
    float fx = float(x) + 0.5 + sampleFilter(filterU.x);
    float fy = float(y) + 0.5 + sampleFilter(filterU.y);
    float aspect = float(width) / float(height);
    float ndcX = 2.0 * fx / float(width) - 1.0;
    float ndcY = 1.0 - 2.0 * fy / float(height);
    vec3 origin = vec3(0.0), dir;
    if (orthographic != 0) {
        origin = vec3(ndcX * ymag * aspect, ndcY * ymag, 0.0);
        dir = vec3(0.0, 0.0, -1.0);
    } else {
        dir = normalize(vec3(ndcX * tanHalfFov * aspect, ndcY * tanHalfFov, -1.0));
        if (apertureRadius > 0.0) {
            vec2 lens = sampleDisk(stratified2D(uint(pass), sampleKey(pixel, PT_CAMERA_BOUNCE, PT_PAIR_LENS, uint(seed)))) * apertureRadius;
            vec3 focus = dir * (focusDistance / -dir.z);
            origin = vec3(lens, 0.0);
            dir = normalize(focus - origin);
        }
    }
    PathState s;
    s.origin = vec4((cameraToWorld * vec4(origin, 1.0)).xyz, 0.0);
    s.direction = vec4(normalize(mat3(cameraToWorld) * dir), 1.0);
    s.throughput = vec4(1.0, 1.0, 1.0, 0.0);
    s.passed = vec4(0.0);
    s.radiance = vec4(0.0);
    s.albedo = vec4(0.0);
    s.emission = vec4(0.0);
    s.normal = vec4(0.0);
    s.medium = vec4(0.0);
    s.outerMedium = vec4(0.0);
    paths[pixel] = s;
    queues[QUEUE_HEADER_WORDS + pixel] = pixel;
}
