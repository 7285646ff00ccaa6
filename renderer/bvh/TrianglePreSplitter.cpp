#include "TrianglePreSplitter.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace lucent {

namespace {
/// Grid levels tried: 2^20 cells per axis is finer than any split the budget pays for.
constexpr int kMaxLevel = 20;

/// Full surface area of a box (the SAH's half area, doubled).
double surfaceArea(const BvhBox& b) { return 2.0 * b.halfArea(); }

double triangleArea(const BvhTriangle& t)
{
    glm::dvec3 a(t.v0), b(t.v1), c(t.v2);
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

BvhBox boxOf(const BvhTriangle& t)
{
    BvhBox b;
    b.grow(t.v0);
    b.grow(t.v1);
    b.grow(t.v2);
    return b;
}

/// A convex polygon: a triangle clipped by at most six box planes has at most nine corners.
struct Polygon
{
    std::array<glm::vec3, 12> p;
    int n = 0;
};

/// Keeps the part of `in` with coordinate `axis` <= plane (keepBelow) or >= plane. Points made on
/// the plane get exactly the plane's coordinate.
Polygon clip(const Polygon& in, int axis, float plane, bool keepBelow)
{
    Polygon out;
    auto inside = [&](const glm::vec3& q) { return keepBelow ? q[axis] <= plane : q[axis] >= plane; };
    for (int i = 0; i < in.n; ++i) {
        const glm::vec3& a = in.p[i];
        const glm::vec3& b = in.p[(i + 1) % in.n];
        bool ia = inside(a), ib = inside(b);
        if (ia && out.n < int(out.p.size()))
            out.p[out.n++] = a;
        if (ia != ib && out.n < int(out.p.size())) {
            double s = (double(plane) - a[axis]) / (double(b[axis]) - a[axis]);
            glm::vec3 q = glm::vec3(glm::dvec3(a) + (glm::dvec3(b) - glm::dvec3(a)) * s);
            q[axis] = plane;
            out.p[out.n++] = q;
        }
    }
    return out;
}

/// Bounds of the part of triangle `t` inside `box`, or an empty box. The computed corners carry
/// rounding, so the bounds are widened a little and then cut back to `box`, which holds the exact
/// piece: the result never misses any of it.
BvhBox clippedBounds(const BvhTriangle& t, const BvhBox& box)
{
    Polygon poly;
    poly.p[0] = t.v0;
    poly.p[1] = t.v1;
    poly.p[2] = t.v2;
    poly.n = 3;
    for (int axis = 0; axis < 3 && poly.n > 0; ++axis) {
        poly = clip(poly, axis, box.min[axis], false);
        poly = clip(poly, axis, box.max[axis], true);
    }
    BvhBox out;
    for (int i = 0; i < poly.n; ++i)
        out.grow(poly.p[i]);
    if (out.empty())
        return out;
    for (int axis = 0; axis < 3; ++axis) {
        // Corners are computed in double and rounded once: one float step outward covers them.
        out.min[axis] = std::max(std::nextafter(out.min[axis], -INFINITY), box.min[axis]);
        out.max[axis] = std::min(std::nextafter(out.max[axis], INFINITY), box.max[axis]);
    }
    return out;
}
} // namespace

TrianglePreSplitter::TrianglePreSplitter(std::span<const BvhTriangle> triangles,
                                         std::span<const std::uint32_t> valid, float budget)
    : triangles_(triangles), valid_(valid), budget_(budget)
{
    for (std::uint32_t i : valid_)
        scene_.grow(boxOf(triangles_[i]));
}

TrianglePreSplitter::Plane TrianglePreSplitter::bestPlane(const BvhBox& box) const
{
    Plane best;
    float bestExtent = 0.0f;
    for (int axis = 0; axis < 3; ++axis) {
        const double origin = scene_.min[axis];
        const double extent = double(scene_.max[axis]) - origin;
        if (!(extent > 0.0) || !(box.max[axis] > box.min[axis]))
            continue;
        const double a = (box.min[axis] - origin) / extent, b = (box.max[axis] - origin) / extent;
        const int maxLevel = best.level ? best.level : kMaxLevel; // only as coarse or coarser
        for (int level = 1; level <= maxLevel; ++level) {
            const double cells = std::ldexp(1.0, level);
            const double k = std::floor(a * cells) + 1.0;
            if (k / cells >= b)
                continue;
            const float position = float(origin + extent * (k / cells));
            if (!(position > box.min[axis] && position < box.max[axis]))
                continue; // rounded onto the box's face: not a cut
            const float boxExtent = box.max[axis] - box.min[axis];
            if (best.level == 0 || level < best.level || boxExtent > bestExtent) {
                best = {axis, level, position};
                bestExtent = boxExtent;
            }
            break;
        }
    }
    return best;
}

void TrianglePreSplitter::split(const BvhTriangle& t, std::uint32_t index, const BvhBox& box,
                                std::uint32_t splits, std::vector<BvhReference>& out) const
{
    Plane plane = splits > 0 ? bestPlane(box) : Plane{};
    BvhBox below, above;
    if (plane.level > 0) {
        below = box;
        below.max[plane.axis] = plane.position;
        above = box;
        above.min[plane.axis] = plane.position;
        below = clippedBounds(t, below);
        above = clippedBounds(t, above);
    }
    if (plane.level == 0 || (below.empty() && above.empty())) {
        out.push_back({box.min, index, box.max});
        return;
    }
    if (below.empty() || above.empty()) {
        // The triangle only touches the plane: nothing to divide, but the box shrinks.
        split(t, index, below.empty() ? above : below, splits, out);
        return;
    }
    // The remaining splits go to the two pieces in proportion to their box areas.
    const double wb = surfaceArea(below), wa = surfaceArea(above);
    const std::uint32_t rest = splits - 1;
    std::uint32_t toBelow = wb + wa > 0.0 ? std::uint32_t(std::floor(rest * wb / (wb + wa) + 0.5)) : rest / 2;
    toBelow = std::min(toBelow, rest);
    split(t, index, below, toBelow, out);
    split(t, index, above, rest - toBelow, out);
}

std::vector<BvhReference> TrianglePreSplitter::references() const
{
    const std::size_t n = valid_.size();
    // Priority (Karras & Aila): how much box area splitting could remove, weighted by how coarse
    // the first grid plane through the box is, to the power 1/3.
    std::vector<double> priority(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const BvhTriangle& t = triangles_[valid_[i]];
        const BvhBox box = boxOf(t);
        const Plane plane = bestPlane(box);
        if (plane.level == 0)
            continue;
        const double waste = surfaceArea(box) - 2.0 * triangleArea(t);
        if (waste > 0.0)
            priority[i] = std::cbrt(std::ldexp(waste, -plane.level));
    }

    // Splits per triangle: floor(D * priority), with the largest D that stays within budget
    // (bisection over D; the sum only grows with D).
    const double budget = std::floor(double(budget_) * double(n));
    double total = 0.0;
    for (double p : priority)
        total += p;
    std::vector<std::uint32_t> splits(n, 0);
    if (budget >= 1.0 && total > 0.0) {
        auto used = [&](double d) {
            double sum = 0.0;
            for (double p : priority)
                sum += std::floor(d * p);
            return sum;
        };
        double lo = budget / total, hi = lo;
        while (used(hi) <= budget && hi < lo * 1e6)
            hi *= 2.0;
        for (int iteration = 0; iteration < 40; ++iteration) {
            double mid = 0.5 * (lo + hi);
            (used(mid) <= budget ? lo : hi) = mid;
        }
        for (std::size_t i = 0; i < n; ++i)
            splits[i] = std::uint32_t(std::min(std::floor(lo * priority[i]), 1e6));
    }

    std::vector<BvhReference> refs;
    refs.reserve(n + std::size_t(budget) + 1);
    for (std::size_t i = 0; i < n; ++i) {
        const BvhTriangle& t = triangles_[valid_[i]];
        split(t, valid_[i], boxOf(t), splits[i], refs);
    }
    return refs;
}

} // namespace lucent
