// BVH ray traversal in GLSL over the layout the C++ builders write (shared/BvhNode.h): the same
// watertight ray/triangle test (Woop, Benthin & Wald 2013, double fallback on edges) and the same
// robust slab test as renderer/bvh/BvhTraversal.cpp, so GPU and CPU hits agree.
//
// The including shader declares, before including this file:
//   buffer BvhNodes    { GpuBvhNode bvhNodes[]; };
//   buffer BvhRefs     { uint bvhTriangleRefs[]; };
//   buffer BvhTriangles { float bvhTriangles[]; };   // 9 floats per triangle: v0, v1, v2
#ifndef LUCENT_BVH_TRAVERSAL_GLSL
#define LUCENT_BVH_TRAVERSAL_GLSL

#define BVH_MAX_DEPTH 64
// 1 + 2 gamma(3): widens the far slab so rounding never culls a box the exact ray enters.
#define BVH_FAR_SCALE (1.0 + 4.0 * 5.9604644775390625e-8)
#define BVH_NO_HIT 0xffffffffu

struct BvhHitInfo
{
    float t, u, v;
    uint triangle; // BVH_NO_HIT when nothing was hit
};

struct WatertightRay
{
    int kx, ky, kz;
    vec3 o; // origin in (kx, ky, kz) order
    vec3 s; // shear sx, sy and sz = 1 / d[kz]
};

WatertightRay makeWatertightRay(vec3 origin, vec3 direction)
{
    WatertightRay r;
    vec3 a = abs(direction);
    r.kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    r.kx = (r.kz + 1) % 3;
    r.ky = (r.kx + 1) % 3;
    if (direction[r.kz] < 0.0) {
        int swap = r.kx;
        r.kx = r.ky;
        r.ky = swap;
    }
    r.o = vec3(origin[r.kx], origin[r.ky], origin[r.kz]);
    r.s = vec3(direction[r.kx] / direction[r.kz], direction[r.ky] / direction[r.kz], 1.0 / direction[r.kz]);
    return r;
}

float bvhCoord(uint triangle, int vertex, int axis) { return bvhTriangles[triangle * 9u + uint(vertex * 3 + axis)]; }

bool intersectWatertight(WatertightRay r, uint tri, float tMin, float tMax, out float t, out float u, out float v)
{
    // precise: no fused multiply-adds, so the edge functions round as the C++ ones do.
    precise float az = bvhCoord(tri, 0, r.kz) - r.o.z, bz = bvhCoord(tri, 1, r.kz) - r.o.z, cz = bvhCoord(tri, 2, r.kz) - r.o.z;
    precise float ax = (bvhCoord(tri, 0, r.kx) - r.o.x) - r.s.x * az, ay = (bvhCoord(tri, 0, r.ky) - r.o.y) - r.s.y * az;
    precise float bx = (bvhCoord(tri, 1, r.kx) - r.o.x) - r.s.x * bz, by = (bvhCoord(tri, 1, r.ky) - r.o.y) - r.s.y * bz;
    precise float cx = (bvhCoord(tri, 2, r.kx) - r.o.x) - r.s.x * cz, cy = (bvhCoord(tri, 2, r.ky) - r.o.y) - r.s.y * cz;
    precise float eu = cx * by - cy * bx, ev = ax * cy - ay * cx, ew = bx * ay - by * ax;
    if (eu == 0.0 || ev == 0.0 || ew == 0.0) {
        eu = float(double(cx) * double(by) - double(cy) * double(bx));
        ev = float(double(ax) * double(cy) - double(ay) * double(cx));
        ew = float(double(bx) * double(ay) - double(by) * double(ax));
    }
    t = u = v = 0.0;
    if ((eu < 0.0 || ev < 0.0 || ew < 0.0) && (eu > 0.0 || ev > 0.0 || ew > 0.0))
        return false;
    precise float det = eu + ev + ew;
    if (det == 0.0)
        return false;
    precise float hitT = (eu * (r.s.z * az) + ev * (r.s.z * bz) + ew * (r.s.z * cz)) / det;
    if (!(hitT > tMin && hitT < tMax))
        return false;
    t = hitT;
    float inv = 1.0 / det;
    u = ev * inv;
    v = ew * inv;
    return true;
}

// Slab minimum/maximum that ignore a NaN slab (a ray in a box face, parallel to it).
float bvhMinFirst(float slab, float acc) { return slab < acc ? slab : acc; }
float bvhMaxFirst(float slab, float acc) { return slab > acc ? slab : acc; }

// Entry distance into node `n`'s box within [tMin, tMax]; +inf when missed.
float bvhEnterBox(uint n, vec3 origin, vec3 invDir, float tMin, float tMax)
{
    vec3 lo = bvhNodes[n].min, hi = bvhNodes[n].max;
    vec3 nearP = mix(lo, hi, lessThan(invDir, vec3(0.0)));
    vec3 farP = mix(hi, lo, lessThan(invDir, vec3(0.0)));
    precise vec3 tn = (nearP - origin) * invDir;
    precise vec3 tf = (farP - origin) * invDir;
    float tNear = bvhMaxFirst(tn.z, bvhMaxFirst(tn.y, bvhMaxFirst(tn.x, tMin)));
    float tFar = bvhMinFirst(tf.z, bvhMinFirst(tf.y, bvhMinFirst(tf.x, tMax)));
    return tNear <= tFar * BVH_FAR_SCALE ? tNear : uintBitsToFloat(0x7f800000u);
}

bool bvhFinite(vec3 p) { return all(lessThan(abs(p), vec3(uintBitsToFloat(0x7f800000u)))); }

// anyHit: stop at the first hit in (tMin, tMax) (shadow rays).
BvhHitInfo bvhTrace(vec3 origin, vec3 direction, float tMin, float tMax, bool anyHit)
{
    BvhHitInfo hit;
    hit.t = tMax;
    hit.u = hit.v = 0.0;
    hit.triangle = BVH_NO_HIT;
    const float inf = uintBitsToFloat(0x7f800000u);
    if (!bvhFinite(origin) || !bvhFinite(direction) || isnan(tMin))
        return hit;
    if (bvhNodes[0].triangleCount == 0u && bvhNodes[0].firstChildOrTriangle == 0u)
        return hit; // the empty tree's root
    vec3 invDir = 1.0 / direction;
    WatertightRay wr = makeWatertightRay(origin, direction);
    float best = tMax;
    if (bvhEnterBox(0u, origin, invDir, tMin, best) == inf)
        return hit;
    uint stackNode[BVH_MAX_DEPTH];
    float stackT[BVH_MAX_DEPTH];
    int top = 0;
    uint index = 0u;
    for (;;) {
        uint count = bvhNodes[index].triangleCount;
        uint first = bvhNodes[index].firstChildOrTriangle;
        bool descend = false;
        if (count > 0u) {
            for (uint i = first; i < first + count; ++i) {
                uint id = bvhTriangleRefs[i];
                float t, u, v;
                if (intersectWatertight(wr, id, tMin, best, t, u, v)) {
                    best = t;
                    hit.t = t;
                    hit.u = u;
                    hit.v = v;
                    hit.triangle = id;
                    if (anyHit)
                        return hit;
                }
            }
        } else {
            float d0 = bvhEnterBox(first, origin, invDir, tMin, best);
            float d1 = bvhEnterBox(first + 1u, origin, invDir, tMin, best);
            uint nearNode = first, farNode = first + 1u;
            if (d1 < d0) {
                float s = d0; d0 = d1; d1 = s;
                nearNode = first + 1u;
                farNode = first;
            }
            if (d0 != inf) {
                if (d1 != inf && top < BVH_MAX_DEPTH) {
                    stackNode[top] = farNode;
                    stackT[top] = d1;
                    ++top;
                }
                index = nearNode;
                descend = true;
            }
        }
        if (descend)
            continue;
        // The nearest pending subtree that can still hold a closer hit.
        bool popped = false;
        while (top > 0) {
            --top;
            if (anyHit || stackT[top] <= best * BVH_FAR_SCALE) {
                index = stackNode[top];
                popped = true;
                break;
            }
        }
        if (!popped)
            return hit;
    }
}

#endif
