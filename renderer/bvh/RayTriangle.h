#pragma once
// Watertight ray/triangle intersection after Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection" (JCGT 2013): the triangle is sheared into a space where the ray runs along +z
// from the origin, and the three edge functions are evaluated there (falling back to double when
// one is exactly zero), so a ray through a shared edge or vertex hits at least one of the
// triangles around it instead of slipping between them.

#include "Bvh.h"

#include <glm/glm.hpp>

#include <cmath>
#include <utility>

namespace lucent {

/// Per-ray constants of the test: the axis permutation, the origin in permuted order, the shear.
struct WatertightRay
{
    int kx = 0, ky = 1, kz = 2;
    float ox = 0, oy = 0, oz = 0;
    float sx = 0, sy = 0, sz = 1;
};

inline WatertightRay makeWatertightRay(const glm::vec3& origin, const glm::vec3& direction)
{
    WatertightRay r;
    glm::vec3 a = glm::abs(direction);
    r.kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    if (direction[r.kz] < 0.0f)
        std::swap(r.kx, r.ky); // keeps the winding, so the sign tests below need no special case
    r.ox = origin[r.kx];
    r.oy = origin[r.ky];
    r.oz = origin[r.kz];
    r.sx = direction[r.kx] / direction[r.kz];
    r.sy = direction[r.ky] / direction[r.kz];
    r.sz = 1.0f / direction[r.kz];
    return r;
}

static_assert(sizeof(BvhTriangle) == 9 * sizeof(float), "read as nine floats below");

/// True when the ray meets the triangle at a distance in (tMin, tMax); then t and the barycentric
/// weights of v1 (u) and v2 (v). Degenerate triangles and NaN rays never hit.
inline bool intersectWatertight(const WatertightRay& r, const BvhTriangle& tri, float tMin, float tMax,
                                float& t, float& u, float& v)
{
    // The vertices' coordinates in the ray's permuted order, read straight from memory (a
    // variable index into a glm vector compiles to a switch).
    const float* p = &tri.v0.x;
    const float az0 = p[r.kz] - r.oz, bz0 = p[3 + r.kz] - r.oz, cz0 = p[6 + r.kz] - r.oz;
    const float ax = (p[r.kx] - r.ox) - r.sx * az0, ay = (p[r.ky] - r.oy) - r.sy * az0;
    const float bx = (p[3 + r.kx] - r.ox) - r.sx * bz0, by = (p[3 + r.ky] - r.oy) - r.sy * bz0;
    const float cx = (p[6 + r.kx] - r.ox) - r.sx * cz0, cy = (p[6 + r.ky] - r.oy) - r.sy * cz0;
    float eu = cx * by - cy * bx, ev = ax * cy - ay * cx, ew = bx * ay - by * ax;
    // Bitwise | on the comparisons: no branch per edge (most tests in a leaf miss, unpredictably).
    if ((eu == 0.0f) | (ev == 0.0f) | (ew == 0.0f)) {
        // On an edge in float: decide in double, so both triangles sharing it agree.
        eu = float(double(cx) * by - double(cy) * bx);
        ev = float(double(ax) * cy - double(ay) * cx);
        ew = float(double(bx) * ay - double(by) * ax);
    }
    if (((eu < 0.0f) | (ev < 0.0f) | (ew < 0.0f)) & ((eu > 0.0f) | (ev > 0.0f) | (ew > 0.0f)))
        return false;
    const float det = eu + ev + ew;
    if (det == 0.0f)
        return false;
    const float hitT = (eu * (r.sz * az0) + ev * (r.sz * bz0) + ew * (r.sz * cz0)) / det;
    if (!(hitT > tMin && hitT < tMax))
        return false; // also refuses NaN
    t = hitT;
    const float inv = 1.0f / det;
    u = ev * inv;
    v = ew * inv;
    return true;
}

} // namespace lucent
