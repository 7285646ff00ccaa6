// The wide traversal for one node width, included by WideBvhTraversal.cpp once per width inside
// a namespace of its own (the 8-wide copy under an AVX2 target): LUCENT_WIDE_N is 4 or 8.
// Closest and any hit: N slab tests per SIMD instruction, children visited nearest first, N
// watertight triangle tests per SIMD instruction with the scalar test's arithmetic.
// No include guard and no includes: WideBvhTraversal.cpp includes what this needs first.

/// As in the binary traversal (BvhTraversal.cpp): the far distance widened by 1 + 2*gamma(3).
constexpr float kFarScale = 1.0f + 4.0f * 0x1.0p-24f;

constexpr int N = LUCENT_WIDE_N;
// The few SIMD operations the kernel uses, on N lanes. Comparisons are ordered (false on NaN).
#if LUCENT_WIDE_N == 8
using Lanes = __m256;
inline Lanes set1(float x) { return _mm256_set1_ps(x); }
inline Lanes load(const float* p) { return _mm256_load_ps(p); }
inline void store(float* p, Lanes a) { _mm256_store_ps(p, a); }
inline Lanes add(Lanes a, Lanes b) { return _mm256_add_ps(a, b); }
inline Lanes sub(Lanes a, Lanes b) { return _mm256_sub_ps(a, b); }
inline Lanes mul(Lanes a, Lanes b) { return _mm256_mul_ps(a, b); }
inline Lanes div(Lanes a, Lanes b) { return _mm256_div_ps(a, b); }
inline Lanes max(Lanes a, Lanes b) { return _mm256_max_ps(a, b); }
inline Lanes min(Lanes a, Lanes b) { return _mm256_min_ps(a, b); }
inline Lanes bitOr(Lanes a, Lanes b) { return _mm256_or_ps(a, b); }
inline Lanes bitAnd(Lanes a, Lanes b) { return _mm256_and_ps(a, b); }
inline Lanes andNot(Lanes a, Lanes b) { return _mm256_andnot_ps(a, b); }
inline Lanes equal(Lanes a, Lanes b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
inline Lanes less(Lanes a, Lanes b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
inline Lanes lessEqual(Lanes a, Lanes b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
inline Lanes greater(Lanes a, Lanes b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
inline int bits(Lanes a) { return _mm256_movemask_ps(a); }
inline const WideTriangleGroup<N>* groups_(const WideBvh& bvh) { return bvh.groups8.data(); }
#elif defined(LUCENT_WIDE_SSE2)
using Lanes = __m128;
inline Lanes set1(float x) { return _mm_set1_ps(x); }
inline Lanes load(const float* p) { return _mm_load_ps(p); }
inline void store(float* p, Lanes a) { _mm_store_ps(p, a); }
inline Lanes add(Lanes a, Lanes b) { return _mm_add_ps(a, b); }
inline Lanes sub(Lanes a, Lanes b) { return _mm_sub_ps(a, b); }
inline Lanes mul(Lanes a, Lanes b) { return _mm_mul_ps(a, b); }
inline Lanes div(Lanes a, Lanes b) { return _mm_div_ps(a, b); }
inline Lanes max(Lanes a, Lanes b) { return _mm_max_ps(a, b); }
inline Lanes min(Lanes a, Lanes b) { return _mm_min_ps(a, b); }
inline Lanes bitOr(Lanes a, Lanes b) { return _mm_or_ps(a, b); }
inline Lanes bitAnd(Lanes a, Lanes b) { return _mm_and_ps(a, b); }
inline Lanes andNot(Lanes a, Lanes b) { return _mm_andnot_ps(a, b); }
inline Lanes equal(Lanes a, Lanes b) { return _mm_cmpeq_ps(a, b); }
inline Lanes less(Lanes a, Lanes b) { return _mm_cmplt_ps(a, b); }
inline Lanes lessEqual(Lanes a, Lanes b) { return _mm_cmple_ps(a, b); }
inline Lanes greater(Lanes a, Lanes b) { return _mm_cmpgt_ps(a, b); }
inline int bits(Lanes a) { return _mm_movemask_ps(a); }
inline const WideTriangleGroup<N>* groups_(const WideBvh& bvh) { return bvh.groups4.data(); }
#else
// Without SSE (not x86): the same operations a lane at a time, comparisons as all-ones masks,
// max and min as SSE defines them (the second operand where either is NaN).
struct Lanes
{
    float v[4];
};
template <typename F>
inline Lanes each(Lanes a, Lanes b, F f)
{
    Lanes r;
    for (int i = 0; i < 4; ++i)
        r.v[i] = f(a.v[i], b.v[i]);
    return r;
}
inline float maskOf(bool b) { return std::bit_cast<float>(b ? ~0u : 0u); }
template <typename F>
inline Lanes bitwise(Lanes a, Lanes b, F f)
{
    return each(a, b, [f](float x, float y) {
        return std::bit_cast<float>(f(std::bit_cast<std::uint32_t>(x), std::bit_cast<std::uint32_t>(y)));
    });
}
inline Lanes set1(float x) { return {{x, x, x, x}}; }
inline Lanes load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline void store(float* p, Lanes a) { std::copy(a.v, a.v + 4, p); }
inline Lanes add(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return x + y; }); }
inline Lanes sub(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return x - y; }); }
inline Lanes mul(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return x * y; }); }
inline Lanes div(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return x / y; }); }
inline Lanes max(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return x > y ? x : y; }); }
inline Lanes min(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return x < y ? x : y; }); }
inline Lanes bitOr(Lanes a, Lanes b) { return bitwise(a, b, [](std::uint32_t x, std::uint32_t y) { return x | y; }); }
inline Lanes bitAnd(Lanes a, Lanes b) { return bitwise(a, b, [](std::uint32_t x, std::uint32_t y) { return x & y; }); }
inline Lanes andNot(Lanes a, Lanes b) { return bitwise(a, b, [](std::uint32_t x, std::uint32_t y) { return ~x & y; }); }
inline Lanes equal(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return maskOf(x == y); }); }
inline Lanes less(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return maskOf(x < y); }); }
inline Lanes lessEqual(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return maskOf(x <= y); }); }
inline Lanes greater(Lanes a, Lanes b) { return each(a, b, [](float x, float y) { return maskOf(x > y); }); }
inline int bits(Lanes a)
{
    int m = 0;
    for (int i = 0; i < 4; ++i)
        m |= int(std::bit_cast<std::uint32_t>(a.v[i]) >> 31) << i;
    return m;
}
inline const WideTriangleGroup<N>* groups_(const WideBvh& bvh) { return bvh.groups4.data(); }
#endif
constexpr int kAllLanes = (1 << N) - 1;

inline bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct WideRay
{
    Lanes ox, oy, oz;
    Lanes ix, iy, iz; ///< 1 / direction, +-inf on zero components
    /// The same times kFarScale, for the far planes: the widening costs no multiplication per
    /// node (and none in series after the minimum); as many roundings as widening the minimum.
    Lanes fx, fy, fz;
    /// Rows of WideBvhNode::bounds holding the near and far planes per axis, by direction sign.
    int nearX, nearY, nearZ, farX, farY, farZ;
    Lanes tMin;
    // The watertight test's constants (see makeWatertightRay), broadcast.
    int kx, ky, kz;
    Lanes wx, wy, wz, sx, sy, sz;
};

/// The slab test's constants; the watertight test's come with the first leaf (prepareTriangles):
/// many rays, incoherent ones above all, leave the tree before reaching one.
inline WideRay prepare(const BvhRay& ray)
{
    WideRay r;
    const glm::vec3 inv = 1.0f / ray.direction;
    r.ox = set1(ray.origin.x);
    r.oy = set1(ray.origin.y);
    r.oz = set1(ray.origin.z);
    r.ix = set1(inv.x);
    r.iy = set1(inv.y);
    r.iz = set1(inv.z);
    r.fx = set1(inv.x * kFarScale);
    r.fy = set1(inv.y * kFarScale);
    r.fz = set1(inv.z * kFarScale);
    // min rows 0-2, max rows 3-5; a negative direction enters through the maximum.
    r.nearX = std::signbit(inv.x) ? 3 : 0;
    r.nearY = std::signbit(inv.y) ? 4 : 1;
    r.nearZ = std::signbit(inv.z) ? 5 : 2;
    r.farX = 3 - r.nearX;
    r.farY = 5 - r.nearY;
    r.farZ = 7 - r.nearZ;
    r.tMin = set1(ray.tMin);
    return r;
}

inline void prepareTriangles(WideRay& r, const BvhRay& ray)
{
    const WatertightRay w = makeWatertightRay(ray.origin, ray.direction);
    r.kx = w.kx;
    r.ky = w.ky;
    r.kz = w.kz;
    r.wx = set1(w.ox);
    r.wy = set1(w.oy);
    r.wz = set1(w.oz);
    r.sx = set1(w.sx);
    r.sy = set1(w.sy);
    r.sz = set1(w.sz);
}

/// Bit i set when the ray enters child i within [tMin, tMax]; the entry distances in `tNear`.
/// max(slab, acc) returns acc when slab is NaN, as the binary traversal's maxFirst does: a NaN
/// slab (a ray in a box face, parallel to it) counts as inside.
inline int enterChildren(const WideBvhNode<N>& n, const WideRay& r, float tMax, float* tNear)
{
    const Lanes nx = mul(sub(load(n.bounds[r.nearX]), r.ox), r.ix);
    const Lanes ny = mul(sub(load(n.bounds[r.nearY]), r.oy), r.iy);
    const Lanes nz = mul(sub(load(n.bounds[r.nearZ]), r.oz), r.iz);
    const Lanes fx = mul(sub(load(n.bounds[r.farX]), r.ox), r.fx);
    const Lanes fy = mul(sub(load(n.bounds[r.farY]), r.oy), r.fy);
    const Lanes fz = mul(sub(load(n.bounds[r.farZ]), r.oz), r.fz);
    const Lanes near = max(nz, max(ny, max(nx, r.tMin)));
    const Lanes far = min(fz, min(fy, min(fx, set1(tMax * kFarScale))));
    store(tNear, near);
    return bits(lessEqual(near, far));
}

/// The watertight test (RayTriangle.h) on N triangles: the same operations in the same order, so
/// each lane's result is bit for bit the scalar one. Returns the mask of lanes hit within
/// (tMin, tMax) with their distances in `t`, and the edge functions for the barycentrics.
inline int intersectGroup(const WideTriangleGroup<N>& g, const WideRay& r, float tMax, Lanes& t, Lanes& eu,
                          Lanes& ev, Lanes& ew, Lanes& det)
{
    const float* p = g.v[0];
    const Lanes az0 = sub(load(p + N * r.kz), r.wz);
    const Lanes bz0 = sub(load(p + N * (3 + r.kz)), r.wz);
    const Lanes cz0 = sub(load(p + N * (6 + r.kz)), r.wz);
    const Lanes ax = sub(sub(load(p + N * r.kx), r.wx), mul(r.sx, az0));
    const Lanes ay = sub(sub(load(p + N * r.ky), r.wy), mul(r.sy, az0));
    const Lanes bx = sub(sub(load(p + N * (3 + r.kx)), r.wx), mul(r.sx, bz0));
    const Lanes by = sub(sub(load(p + N * (3 + r.ky)), r.wy), mul(r.sy, bz0));
    const Lanes cx = sub(sub(load(p + N * (6 + r.kx)), r.wx), mul(r.sx, cz0));
    const Lanes cy = sub(sub(load(p + N * (6 + r.ky)), r.wy), mul(r.sy, cz0));
    eu = sub(mul(cx, by), mul(cy, bx));
    ev = sub(mul(ax, cy), mul(ay, cx));
    ew = sub(mul(bx, ay), mul(by, ax));
    const Lanes zero = set1(0.0f);
    const int onEdge = bits(bitOr(bitOr(equal(eu, zero), equal(ev, zero)), equal(ew, zero)));
    if (onEdge) {
        // Rare (a ray through an edge or vertex, or a degenerate triangle): those lanes in double.
        alignas(32) float e[3][N], x[6][N];
        store(e[0], eu);
        store(e[1], ev);
        store(e[2], ew);
        store(x[0], ax);
        store(x[1], ay);
        store(x[2], bx);
        store(x[3], by);
        store(x[4], cx);
        store(x[5], cy);
        for (int i = 0; i < N; ++i)
            if (onEdge & (1 << i)) {
                e[0][i] = float(double(x[4][i]) * x[3][i] - double(x[5][i]) * x[2][i]);
                e[1][i] = float(double(x[0][i]) * x[5][i] - double(x[1][i]) * x[4][i]);
                e[2][i] = float(double(x[2][i]) * x[1][i] - double(x[3][i]) * x[0][i]);
            }
        eu = load(e[0]);
        ev = load(e[1]);
        ew = load(e[2]);
    }
    const Lanes negative = bitOr(bitOr(less(eu, zero), less(ev, zero)), less(ew, zero));
    const Lanes positive = bitOr(bitOr(greater(eu, zero), greater(ev, zero)), greater(ew, zero));
    int valid = ~bits(bitAnd(negative, positive)) & kAllLanes;
    if (!valid)
        return 0;
    det = add(add(eu, ev), ew);
    t = div(add(add(mul(eu, mul(r.sz, az0)), mul(ev, mul(r.sz, bz0))), mul(ew, mul(r.sz, cz0))), det);
    // NaN distances (NaN padding lanes, det 0 giving 0/0) fail both comparisons.
    const Lanes inside = bitAnd(greater(t, r.tMin), less(t, set1(tMax)));
    valid &= bits(andNot(equal(det, zero), inside));
    return valid;
}

struct StackEntry
{
    std::uint32_t ref;
    float t;
};

/// Where a traversal stands: the pending subtrees, the next reference, the closest hit so far.
struct Traversal
{
    /// Each level pushes at most N - 1 siblings.
    StackEntry stack[(N - 1) * WideBvh::kMaxDepth + 1];
    int top = 0;
    std::uint32_t ref = 0;
    float tMax;
    bool found = false;
};

/// Runs the traversal `s` to its end (true). Without Triangles it stops (false) at the first
/// leaf instead, with s.ref that leaf: the caller prepares the triangle test and goes on with
/// Triangles, so rays that meet no leaf never pay for that preparation and the loop keeps
/// its registers.
template <bool AnyHit, bool Triangles>
inline bool walk(const WideBvhNode<N>* nodes, const WideBvh& bvh, const WideRay& r, Traversal& s, BvhHit& hit)
{
    const WideTriangleGroup<N>* groups = groups_(bvh);
    std::uint32_t ref = s.ref;
    int top = s.top;
    float tMax = s.tMax;
    StackEntry* stack = s.stack;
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
        } else if constexpr (!Triangles) {
            s.ref = ref;
            s.top = top;
            return false;
        } else {
            const std::uint32_t first = (ref & ~WideBvh::kLeafBit) >> WideBvh::kGroupShift;
            const std::uint32_t end = first + (ref & WideBvh::kMaxLeafGroups);
            for (std::uint32_t gi = first; gi < end; ++gi) {
                Lanes t, eu, ev, ew, det;
                int valid = intersectGroup(groups[gi], r, tMax, t, eu, ev, ew, det);
                if (!valid)
                    continue;
                if constexpr (AnyHit) {
                    s.found = true;
                    return true;
                }
                alignas(32) float ts[N], us[N], vs[N], ds[N];
                store(ts, t);
                int best = __builtin_ctz(unsigned(valid));
                for (valid &= valid - 1; valid; valid &= valid - 1) {
                    const int i = __builtin_ctz(unsigned(valid));
                    if (ts[i] < ts[best])
                        best = i;
                }
                store(us, ev);
                store(vs, ew);
                store(ds, det);
                const float inv = 1.0f / ds[best];
                tMax = ts[best];
                hit.t = ts[best];
                hit.u = us[best] * inv;
                hit.v = vs[best] * inv;
                hit.triangle = bvh.triangle[gi * N + std::uint32_t(best)];
                s.found = true;
            }
        }
        // Pop the nearest pending subtree that can still hold a closer hit.
        for (;;) {
            if (top == 0)
                return true;
            const StackEntry& e = stack[--top];
            if (AnyHit || e.t <= tMax * kFarScale) {
                ref = e.ref;
                break;
            }
        }
    }
}

template <bool AnyHit>
bool traverse(const WideBvhNode<N>* nodes, const WideBvh& bvh, const BvhRay& ray, BvhHit& hit)
{
    // Non-finite rays would enter every box (NaN slabs are ignored) and can hit nothing.
    if (!finite(ray.origin) || !finite(ray.direction) || std::isnan(ray.tMin))
        return false;
    WideRay r = prepare(ray);
    Traversal s;
    s.tMax = AnyHit ? ray.tMax : std::fmin(ray.tMax, hit.t);
    if (walk<AnyHit, false>(nodes, bvh, r, s, hit))
        return false; // no leaf reached, so no hit
    prepareTriangles(r, ray);
    walk<AnyHit, true>(nodes, bvh, r, s, hit);
    return s.found;
}
