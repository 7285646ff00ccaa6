#version 450 core
// Merges voxelization's three r32ui channel images into level 0 of the rgba16f grid:
// premultiplied radiance and opacity (1 where a surface was found, 0 where none).
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(binding = 0, r32ui) uniform readonly uimage3D uVoxelR;
layout(binding = 1, r32ui) uniform readonly uimage3D uVoxelG;
layout(binding = 2, r32ui) uniform readonly uimage3D uVoxelB;
layout(binding = 3, rgba16f) uniform writeonly image3D uGrid;

uniform ivec3 uGridSize;

void main()
{
    ivec3 v = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(v, uGridSize)))
        return;
    uint r = imageLoad(uVoxelR, v).r;
    vec4 voxel = vec4(0.0);
    if (r != 0u)
        voxel = vec4(uintBitsToFloat(r), uintBitsToFloat(imageLoad(uVoxelG, v).r), uintBitsToFloat(imageLoad(uVoxelB, v).r), 1.0);
    imageStore(uGrid, v, voxel);
}
