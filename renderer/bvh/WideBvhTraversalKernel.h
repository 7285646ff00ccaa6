// The wide traversal for one node width, included by WideBvhTraversal.cpp once per width inside
// a namespace of its own (the 8-wide copy under an AVX2 target): LUCENT_WIDE_N is 4 or 8.
// Closest and any hit: N slab tests per SIMD instruction, children visited nearest first, four
// watertight triangle tests per SSE instruction with the scalar test's arithmetic.
// No include guard and no includes: WideBvhTraversal.cpp includes what this needs first.

/// As in the binary traversal (BvhTraversal.cpp): the far distance widened by 1 + 2*gamma(3).
constexpr float kFarScale = 1.0f + 4.0f * 0x1.0p-24f;

constexpr int N = LUCENT_WIDE_N;
#if LUCENT_WIDE_N == 8
using Lanes = __m256;
inline Lanes broadcast(float x) { return _mm256_set1_ps(x); }
#else
using Lanes = __m128;
inline Lanes broadcast(float x) { return _mm_set1_ps(x); }
#endif

inline bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct WideRay
{
    Lanes ox, oy, oz;
    Lanes ix, iy, iz; ///< 1 / direction, +-inf on zero components
    /// Rows of WideBvhNode::bounds holding the near and far planes per axis, by direction sign.
    int nearX, nearY, nearZ, farX, farY, farZ;
    Lanes tMin;
    __m128 tMin4;
    // The watertight test's constants (see makeWatertightRay), broadcast.
    int kx, ky, kz;
    __m128 wx, wy, wz, sx, sy, sz;
    WatertightRay scalar;
};

inline WideRay prepare(const BvhRay& ray)
{
    WideRay r;
    const glm::vec3 inv = 1.0f / ray.direction;
    r.ox = broadcast(ray.origin.x);
    r.oy = broadcast(ray.origin.y);
    r.oz = broadcast(ray.origin.z);
    r.ix = broadcast(inv.x);
    r.iy = broadcast(inv.y);
    r.iz = broadcast(inv.z);
    // min rows 0-2, max rows 3-5; a negative direction enters through the maximum.
    r.nearX = std::signbit(inv.x) ? 3 : 0;
    r.nearY = std::signbit(inv.y) ? 4 : 1;
    r.nearZ = std::signbit(inv.z) ? 5 : 2;
    r.farX = 3 - r.nearX;
    r.farY = 5 - r.nearY;
    r.farZ = 7 - r.nearZ;
    r.tMin = broadcast(ray.tMin);
    r.tMin4 = _mm_set1_ps(ray.tMin);
    r.scalar = makeWatertightRay(ray.origin, ray.direction);
    r.kx = r.scalar.kx;
    r.ky = r.scalar.ky;
    r.kz = r.scalar.kz;
    r.wx = _mm_set1_ps(r.scalar.ox);
    r.wy = _mm_set1_ps(r.scalar.oy);
    r.wz = _mm_set1_ps(r.scalar.oz);
    r.sx = _mm_set1_ps(r.scalar.sx);
    r.sy = _mm_set1_ps(r.scalar.sy);
    r.sz = _mm_set1_ps(r.scalar.sz);
    return r;
}

/// Bit i set when the ray enters child i within [tMin, tMax]; the entry distances in `tNear`.
/// max(slab, acc) returns acc when slab is NaN, as the binary traversal's maxFirst does: a NaN
/// slab (a ray in a box face, parallel to it) counts as inside.
#if LUCENT_WIDE_N == 8
inline int enterChildren(const WideBvhNode<8>& n, const WideRay& r, float tMax, float* tNear)
{
    const __m256 nx = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[r.nearX]), r.ox), r.ix);
    const __m256 ny = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[r.nearY]), r.oy), r.iy);
    const __m256 nz = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[r.nearZ]), r.oz), r.iz);
    const __m256 fx = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[r.farX]), r.ox), r.ix);
    const __m256 fy = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[r.farY]), r.oy), r.iy);
    const __m256 fz = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(n.bounds[r.farZ]), r.oz), r.iz);
    const __m256 near = _mm256_max_ps(nz, _mm256_max_ps(ny, _mm256_max_ps(nx, r.tMin)));
    const __m256 tFar = _mm256_min_ps(fz, _mm256_min_ps(fy, _mm256_min_ps(fx, _mm256_set1_ps(tMax))));
    _mm256_store_ps(tNear, near);
    return _mm256_movemask_ps(_mm256_cmp_ps(near, _mm256_mul_ps(tFar, _mm256_set1_ps(kFarScale)), _CMP_LE_OQ));
}
#else
inline int enterChildren(const WideBvhNode<4>& n, const WideRay& r, float tMax, float* tNear)
{
    const __m128 nx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[r.nearX]), r.ox), r.ix);
    const __m128 ny = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[r.nearY]), r.oy), r.iy);
    const __m128 nz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[r.nearZ]), r.oz), r.iz);
    const __m128 fx = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[r.farX]), r.ox), r.ix);
    const __m128 fy = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[r.farY]), r.oy), r.iy);
    const __m128 fz = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.bounds[r.farZ]), r.oz), r.iz);
    const __m128 near = _mm_max_ps(nz, _mm_max_ps(ny, _mm_max_ps(nx, r.tMin)));
    const __m128 tFar = _mm_min_ps(fz, _mm_min_ps(fy, _mm_min_ps(fx, _mm_set1_ps(tMax))));
    _mm_store_ps(tNear, near);
    return _mm_movemask_ps(_mm_cmple_ps(near, _mm_mul_ps(tFar, _mm_set1_ps(kFarScale))));
}
#endif

/// The watertight test (RayTriangle.h) on four triangles: the same operations in the same order,
/// so each lane's result is bit for bit the scalar one. Returns the mask of lanes hit within
/// (tMin, tMax) with their distances in `t`, and the edge functions for the barycentrics.
inline int intersectGroup(const WideTriangleGroup& g, const WideRay& r, float tMax, __m128& t, __m128& eu,
                          __m128& ev, __m128& ew, __m128& det)
{
    const float* p = g.v[0];
    const __m128 az0 = _mm_sub_ps(_mm_load_ps(p + 4 * r.kz), r.wz);
    const __m128 bz0 = _mm_sub_ps(_mm_load_ps(p + 4 * (3 + r.kz)), r.wz);
    const __m128 cz0 = _mm_sub_ps(_mm_load_ps(p + 4 * (6 + r.kz)), r.wz);
    const __m128 ax = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p + 4 * r.kx), r.wx), _mm_mul_ps(r.sx, az0));
    const __m128 ay = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p + 4 * r.ky), r.wy), _mm_mul_ps(r.sy, az0));
    const __m128 bx = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p + 4 * (3 + r.kx)), r.wx), _mm_mul_ps(r.sx, bz0));
    const __m128 by = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p + 4 * (3 + r.ky)), r.wy), _mm_mul_ps(r.sy, bz0));
    const __m128 cx = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p + 4 * (6 + r.kx)), r.wx), _mm_mul_ps(r.sx, cz0));
    const __m128 cy = _mm_sub_ps(_mm_sub_ps(_mm_load_ps(p + 4 * (6 + r.ky)), r.wy), _mm_mul_ps(r.sy, cz0));
    eu = _mm_sub_ps(_mm_mul_ps(cx, by), _mm_mul_ps(cy, bx));
    ev = _mm_sub_ps(_mm_mul_ps(ax, cy), _mm_mul_ps(ay, cx));
    ew = _mm_sub_ps(_mm_mul_ps(bx, ay), _mm_mul_ps(by, ax));
    const __m128 zero = _mm_setzero_ps();
    const int onEdge = _mm_movemask_ps(
        _mm_or_ps(_mm_or_ps(_mm_cmpeq_ps(eu, zero), _mm_cmpeq_ps(ev, zero)), _mm_cmpeq_ps(ew, zero)));
    if (onEdge) {
        // Rare (a ray through an edge or vertex, or a degenerate triangle): those lanes in double.
        alignas(16) float e[3][4], x[6][4];
        _mm_store_ps(e[0], eu);
        _mm_store_ps(e[1], ev);
        _mm_store_ps(e[2], ew);
        _mm_store_ps(x[0], ax);
        _mm_store_ps(x[1], ay);
        _mm_store_ps(x[2], bx);
        _mm_store_ps(x[3], by);
        _mm_store_ps(x[4], cx);
        _mm_store_ps(x[5], cy);
        for (int i = 0; i < 4; ++i)
            if (onEdge & (1 << i)) {
                e[0][i] = float(double(x[4][i]) * x[3][i] - double(x[5][i]) * x[2][i]);
                e[1][i] = float(double(x[0][i]) * x[5][i] - double(x[1][i]) * x[4][i]);
                e[2][i] = float(double(x[2][i]) * x[1][i] - double(x[3][i]) * x[0][i]);
            }
        eu = _mm_load_ps(e[0]);
        ev = _mm_load_ps(e[1]);
        ew = _mm_load_ps(e[2]);
    }
    const __m128 negative = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(eu, zero), _mm_cmplt_ps(ev, zero)), _mm_cmplt_ps(ew, zero));
    const __m128 positive = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(eu, zero), _mm_cmpgt_ps(ev, zero)), _mm_cmpgt_ps(ew, zero));
    int valid = ~_mm_movemask_ps(_mm_and_ps(negative, positive)) & 0xf;
    if (!valid)
        return 0;
    det = _mm_add_ps(_mm_add_ps(eu, ev), ew);
    t = _mm_div_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(eu, _mm_mul_ps(r.sz, az0)), _mm_mul_ps(ev, _mm_mul_ps(r.sz, bz0))),
                              _mm_mul_ps(ew, _mm_mul_ps(r.sz, cz0))),
                   det);
    // NaN distances (NaN padding lanes, det 0 giving 0/0) fail both comparisons.
    const __m128 inside = _mm_and_ps(_mm_cmpgt_ps(t, r.tMin4), _mm_cmplt_ps(t, _mm_set1_ps(tMax)));
    valid &= _mm_movemask_ps(_mm_andnot_ps(_mm_cmpeq_ps(det, zero), inside));
    return valid;
}

struct StackEntry
{
    std::uint32_t ref;
    float t;
};

template <bool AnyHit>
bool traverse(const WideBvhNode<N>* nodes, const WideBvh& bvh, const BvhRay& ray, BvhHit& hit)
{
    // Non-finite rays would enter every box (NaN slabs are ignored) and can hit nothing.
    if (!finite(ray.origin) || !finite(ray.direction) || std::isnan(ray.tMin))
        return false;
    const WideRay r = prepare(ray);
    const WideTriangleGroup* groups = bvh.groups.data();
    float tMax = AnyHit ? ray.tMax : std::fmin(ray.tMax, hit.t);

    // Each level pushes at most N - 1 siblings.
    StackEntry stack[(N - 1) * WideBvh::kMaxDepth + 1];
    int top = 0;
    std::uint32_t ref = 0;
    bool found = false;
    for (;;) {
        if (!(ref & WideBvh::kLeafBit)) {
            const WideBvhNode<N>& n = nodes[ref];
            alignas(32) float d[N];
            int mask = enterChildren(n, r, tMax, d);
            if (mask != 0) {
                const int first = __builtin_ctz(unsigned(mask));
                mask &= mask - 1;
                if (mask == 0) {
                    ref = n.child[first];
                    continue;
                }
                const int second = __builtin_ctz(unsigned(mask));
                mask &= mask - 1;
                if (mask == 0) {
                    const bool swap = d[second] < d[first];
                    const int nearer = swap ? second : first, farther = swap ? first : second;
                    stack[top++] = {n.child[farther], d[farther]};
                    ref = n.child[nearer];
                    continue;
                }
                // More: sorted farthest first onto the stack, the nearest taken now.
                StackEntry e[N] = {{n.child[first], d[first]}, {n.child[second], d[second]}};
                int count = 2;
                while (mask) {
                    const int i = __builtin_ctz(unsigned(mask));
                    mask &= mask - 1;
                    e[count++] = {n.child[i], d[i]};
                }
                for (int i = 1; i < count; ++i)
                    for (int j = i; j > 0 && e[j - 1].t < e[j].t; --j)
                        std::swap(e[j - 1], e[j]);
                for (int i = 0; i + 1 < count; ++i)
                    stack[top++] = e[i];
                ref = e[count - 1].ref;
                continue;
            }
        } else {
            const std::uint32_t first = (ref & ~WideBvh::kLeafBit) >> WideBvh::kGroupShift;
            const std::uint32_t end = first + (ref & WideBvh::kMaxLeafGroups);
            for (std::uint32_t gi = first; gi < end; ++gi) {
                __m128 t, eu, ev, ew, det;
                int valid = intersectGroup(groups[gi], r, tMax, t, eu, ev, ew, det);
                if (!valid)
                    continue;
                if constexpr (AnyHit)
                    return true;
                alignas(16) float ts[4], us[4], vs[4], ds[4];
                _mm_store_ps(ts, t);
                int best = __builtin_ctz(unsigned(valid));
                for (valid &= valid - 1; valid; valid &= valid - 1) {
                    const int i = __builtin_ctz(unsigned(valid));
                    if (ts[i] < ts[best])
                        best = i;
                }
                _mm_store_ps(us, ev);
                _mm_store_ps(vs, ew);
                _mm_store_ps(ds, det);
                const float inv = 1.0f / ds[best];
                tMax = ts[best];
                hit.t = ts[best];
                hit.u = us[best] * inv;
                hit.v = vs[best] * inv;
                hit.triangle = bvh.triangle[gi * 4 + std::uint32_t(best)];
                found = true;
            }
        }
        // Pop the nearest pending subtree that can still hold a closer hit.
        for (;;) {
            if (top == 0)
                return found;
            const StackEntry& e = stack[--top];
            if (AnyHit || e.t <= tMax * kFarScale) {
                ref = e.ref;
                break;
            }
        }
    }
}

