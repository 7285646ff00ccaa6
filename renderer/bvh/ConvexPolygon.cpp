#include "ConvexPolygon.h"

#include <algorithm>

namespace lucent {

ConvexPolygon::ConvexPolygon(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
    : points_{a, b, c}, count_(3)
{
}

void ConvexPolygon::clip(int axis, double value, bool keepBelow)
{
    if (count_ == 0)
        return;
    // Signed distance, positive inside; Sutherland-Hodgman against one plane.
    auto inside = [&](const glm::dvec3& p) { return keepBelow ? value - p[axis] : p[axis] - value; };
    glm::dvec3 out[maxVertices];
    int n = 0;
    for (int i = 0; i < count_; ++i) {
        const glm::dvec3& a = points_[i];
        const glm::dvec3& b = points_[(i + 1) % count_];
        const double da = inside(a), db = inside(b);
        if (da >= 0.0)
            out[n++] = a;
        if ((da > 0.0 && db < 0.0) || (da < 0.0 && db > 0.0)) {
            glm::dvec3 p = a + (b - a) * (da / (da - db));
            p[axis] = value; // exactly on the plane, whatever the rounding of the lerp
            out[n++] = p;
        }
        if (n == maxVertices) // cannot happen for a convex polygon from a triangle; keeps writes in bounds
            break;
    }
    count_ = n < 3 ? 0 : n;
    std::copy(out, out + count_, points_);
}

void ConvexPolygon::clipToBox(const glm::dvec3& lo, const glm::dvec3& hi)
{
    for (int axis = 0; axis < 3 && count_ > 0; ++axis) {
        clip(axis, lo[axis], false);
        clip(axis, hi[axis], true);
    }
}

double ConvexPolygon::area() const
{
    // Fan from the first vertex: the polygon is convex and planar.
    glm::dvec3 sum(0.0);
    for (int i = 1; i + 1 < count_; ++i)
        sum += glm::cross(points_[i] - points_[0], points_[i + 1] - points_[0]);
    return 0.5 * glm::length(sum);
}

bool ConvexPolygon::bounds(glm::dvec3& lo, glm::dvec3& hi) const
{
    if (count_ == 0)
        return false;
    lo = hi = points_[0];
    for (int i = 1; i < count_; ++i) {
        lo = glm::min(lo, points_[i]);
        hi = glm::max(hi, points_[i]);
    }
    return true;
}

} // namespace lucent
