// The interpolated vertex normal, unit length; or, where it is unusable (NaN, infinite or of zero
// length: a broken file, or a normal that skinning or morphing cancelled out), the triangle's own
// normal from the position's screen derivatives, so that no NaN reaches the lighting, the voxels
// or the image (docs/STABILITY.md, nan-inputs). Call it in uniform control flow: it takes
// derivatives.
vec3 usableNormal(vec3 interpolated, vec3 worldPos)
{
    vec3 face = cross(dFdx(worldPos), dFdy(worldPos));
    float len2 = dot(interpolated, interpolated);
    if (!isnan(len2) && !isinf(len2) && len2 > 1e-20)
        return interpolated * inversesqrt(len2);
    float faceLen2 = dot(face, face);
    if (isnan(faceLen2) || isinf(faceLen2) || !(faceLen2 > 0.0))
        return vec3(0.0, 0.0, 1.0);
    // The derivatives' cross product faces the viewer: front faces keep it, back faces (drawn
    // when double-sided, flipped again by the caller) take the other side.
    face *= inversesqrt(faceLen2);
    return gl_FrontFacing ? face : -face;
}
