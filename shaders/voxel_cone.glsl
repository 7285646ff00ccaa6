// Cone tracing through the voxel grid's mip chain (VXGI): front-to-back accumulation of
// premultiplied radiance and opacity, the mip level following the cone's diameter.
// Texture units: 0 and 5-10 by default; a stage that uses those for other things (voxelize.frag:
// material textures and the shadow map) defines its own before including this.
#ifndef VOXEL_GRID_BINDING
#define VOXEL_GRID_BINDING 0
#define VOXEL_ANISOTROPIC_BINDING 5
#endif
layout(binding = VOXEL_GRID_BINDING) uniform sampler3D uGrid; // level 0 (and the isotropic mips)
// The anisotropic mips (VoxelizePass): level k holds grid level k + 1 as seen by a cone
// travelling +x, -x, +y, -y, +z, -z.
layout(binding = VOXEL_ANISOTROPIC_BINDING) uniform sampler3D uAnisotropic[6];
uniform int uUseAnisotropic;
uniform vec3 uGridMin;
uniform vec3 uGridMax;
uniform float uVoxelSize;  // world units per voxel (cubic)
uniform vec3 uSkyRadiance; // what a cone sees once it leaves the grid unblocked
// Per-frame jitter for temporal accumulation (ConeTracePass; 0 elsewhere): the diffuse cone set
// turned about the normal by uConeRotation radians, the first sample moved by uConeStepJitter
// (-0.5 to 0.5) of a step, so frames sample different directions and distances around the
// unjittered ones.
uniform float uConeRotation;
uniform float uConeStepJitter;

/// Directional mip `grid` (the one facing a cone travelling along axis `axis`, `ahead` = +1 or
/// -1 its sign) at level `level`, two cells deep: the sample composited over the one a cell's
/// width further along. Trilinear lookups blur a wall opaque in one cell of the level into
/// half-opaque cells either side, and a cone sampling every half diameter crossed it keeping
/// about e^-2 of the light behind; two cells deep, every sample within a cell of the wall reads
/// it opaque. Looking ahead only keeps the surface the cone leaves out of its own samples.
vec4 sampleTwoDeep(sampler3D grid, vec3 uvw, float level, int axis, float ahead)
{
    vec3 offset = vec3(0.0);
    offset[axis] = ahead * exp2(level) / float(textureSize(grid, 0)[axis]);
    vec4 front = textureLod(grid, uvw, level);
    return front + (1.0 - front.a) * textureLod(grid, uvw + offset, level);
}

/// The grid at `lod` as a cone travelling along `direction` sees it, from the three directional
/// mips facing it. Colour: their premultiplied samples weighted by the direction's squared
/// components (they sum to 1). Opacity: their transmittances multiplied, each raised to the
/// direction's component along its axis, T = Tx^|dx| Ty^|dy| Tz^|dz|. A surface crosses a cone
/// travelling at an angle to its normal over 1/|d.n| as many samples as one met head on, so
/// each sample carries |d.n| of its transmittance and the whole crossing blocks as much as the
/// head-on one; the squared weights gave a wall only dx^2 of its opacity per sample, and a cone
/// crossing it at 60 degrees kept a third of the light behind it.
vec4 sampleGrid(vec3 uvw, float lod, vec3 direction)
{
    if (uUseAnisotropic == 0 || lod <= 0.0)
        return textureLod(uGrid, uvw, max(lod, 0.0));
    float l = lod - 1.0;
    vec4 x = direction.x > 0.0 ? sampleTwoDeep(uAnisotropic[0], uvw, l, 0, 1.0) : sampleTwoDeep(uAnisotropic[1], uvw, l, 0, -1.0);
    vec4 y = direction.y > 0.0 ? sampleTwoDeep(uAnisotropic[2], uvw, l, 1, 1.0) : sampleTwoDeep(uAnisotropic[3], uvw, l, 1, -1.0);
    vec4 z = direction.z > 0.0 ? sampleTwoDeep(uAnisotropic[4], uvw, l, 2, 1.0) : sampleTwoDeep(uAnisotropic[5], uvw, l, 2, -1.0);
    vec3 w = direction * direction;
    vec4 a = w.x * x + w.y * y + w.z * z;
    if (a.a > 0.0) {
        vec3 transmittance = pow(vec3(1.0) - min(vec3(x.a, y.a, z.a), vec3(0.9999)), abs(direction));
        a *= (1.0 - transmittance.x * transmittance.y * transmittance.z) / a.a;
    }
    // Between level 0 and the first directional level, blend the two.
    return lod < 1.0 ? mix(textureLod(uGrid, uvw, 0.0), a, lod) : a;
}

// Steps are half the cone's diameter, so each sample's opacity is corrected to that length
// (an opaque block seen over half its width is 1 - (1 - a)^0.5 opaque).
const float CONE_STEP = 0.5;

/// `surfaceNormal`: the normal of the surface the cone leaves (origin is a voxel above it). The
/// sample footprint is kept to half the height above that surface: a coarser level's cell (and
/// its trilinear neighbour) would hold the surface's own voxels, and an anisotropic cell puts
/// the surface in front of a cone that has already left it, so a wide cone would darken itself.
vec4 traceCone(vec3 origin, vec3 direction, float tanHalfAngle, vec3 surfaceNormal)
{
    vec4 sum = vec4(0.0);
    vec3 extent = uGridMax - uGridMin;
    float maxDistance = length(extent);
    float t = uVoxelSize * (1.0 + CONE_STEP * uConeStepJitter);
    while (t < maxDistance && sum.a < 0.99) {
        float height = dot(direction, surfaceNormal) * t + uVoxelSize;
        float diameter = max(uVoxelSize, min(2.0 * tanHalfAngle * t, 0.35 * height));
        vec3 uvw = (origin + direction * t - uGridMin) / extent;
        if (any(lessThan(uvw, vec3(0.0))) || any(greaterThan(uvw, vec3(1.0))))
            break;
        vec4 s = sampleGrid(uvw, log2(diameter / uVoxelSize), direction);
        if (s.a > 0.0) {
            float a = 1.0 - pow(1.0 - min(s.a, 0.9999), CONE_STEP);
            s *= a / s.a;
        }
        sum += (1.0 - sum.a) * s;
        t += diameter * CONE_STEP;
    }
    sum.rgb += (1.0 - sum.a) * uSkyRadiance;
    return sum;
}

// Six cones of 60 degrees over the hemisphere around n, one straight up and five at 60 degrees,
// weighted for cos(theta): the cosine-weighted mean radiance (irradiance / pi).
vec3 diffuseCones(vec3 origin, vec3 n)
{
    vec3 t = abs(n.y) < 0.999 ? normalize(cross(n, vec3(0.0, 1.0, 0.0))) : vec3(1.0, 0.0, 0.0);
    vec3 b = cross(n, t);
    const float TAN_30 = 0.57735;
    vec3 sum = 0.25 * traceCone(origin, n, TAN_30, n).rgb;
    for (int i = 0; i < 5; ++i) {
        float phi = 6.2831853 * float(i) / 5.0 + uConeRotation;
        vec3 d = 0.5 * n + 0.8660254 * (cos(phi) * t + sin(phi) * b);
        sum += 0.15 * traceCone(origin, d, TAN_30, n).rgb;
    }
    return sum;
}
