#version 450 core
// One level of the voxel grid's mip chain: each voxel the average of the eight below it.
// The grid holds premultiplied radiance, so the plain average is the right filter for colour
// and opacity alike (a half-empty block is half as opaque and keeps its surfaces' colour).
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(binding = 0) uniform sampler3D uSource; // the grid, read at level uSourceLevel
layout(binding = 0, rgba16f) uniform writeonly image3D uTarget; // the grid at uSourceLevel + 1

uniform int uSourceLevel;
uniform ivec3 uTargetSize;

void main()
{
    ivec3 v = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(v, uTargetSize)))
        return;
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 8; ++i)
        sum += texelFetch(uSource, 2 * v + ivec3(i & 1, (i >> 1) & 1, i >> 2), uSourceLevel);
    imageStore(uTarget, v, sum * 0.125);
}
