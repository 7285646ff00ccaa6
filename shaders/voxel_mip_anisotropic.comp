#version 450 core
// One level of the anisotropic mip chain (the light-leak mitigation): six grids, one per
// direction a cone may travel (+x, -x, +y, -y, +z, -z). Each voxel composites its 2x2x2 block
// front to back along that direction, pair by pair, and averages the four pairs. A wall one
// voxel thick that fills a block's face stays opaque to cones crossing it at every level, where
// the plain average would make it half as opaque per level and let light through.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(binding = 0) uniform sampler3D uSource; // the isotropic level 0, or this direction's level below
layout(binding = 0, rgba16f) uniform writeonly image3D uTarget;

uniform int uSourceLevel;
uniform ivec3 uTargetSize;
uniform int uAxis; // 0, 1, 2: x, y, z
uniform int uSign; // +1: the cone travels towards +axis (the lower child is in front), -1: the other way

void main()
{
    ivec3 v = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(v, uTargetSize)))
        return;
    ivec3 along = ivec3(0);
    along[uAxis] = 1;
    ivec3 frontOffset = uSign > 0 ? ivec3(0) : along;
    ivec3 backOffset = along - frontOffset;
    int a1 = (uAxis + 1) % 3, a2 = (uAxis + 2) % 3;
    vec4 sum = vec4(0.0);
    for (int i = 0; i < 4; ++i) {
        ivec3 across = ivec3(0);
        across[a1] = i & 1;
        across[a2] = i >> 1;
        ivec3 base = 2 * v + across;
        vec4 front = texelFetch(uSource, base + frontOffset, uSourceLevel);
        vec4 back = texelFetch(uSource, base + backOffset, uSourceLevel);
        sum += front + (1.0 - front.a) * back;
    }
    imageStore(uTarget, v, sum * 0.25);
}
