#pragma once
// A convex polygon in 3D cut by axis-aligned planes: a triangle clipped exactly to a box, for
// overlap metrics (BvhStatistics' EPO) and for splitting triangle references at a plane.

#include <glm/glm.hpp>

namespace lucent {

class ConvexPolygon
{
public:
    /// A triangle clipped to the plane x, y or z = value leaves at most 3 + 6 vertices after the
    /// six planes of a box (each plane adds at most one).
    static constexpr int maxVertices = 9;

    ConvexPolygon() = default;
    ConvexPolygon(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

    /// Keeps the part with p[axis] <= value (keepBelow) or p[axis] >= value. Points on the plane
    /// stay on both sides, so a triangle lying in a box face is kept whole by that box.
    void clip(int axis, double value, bool keepBelow);
    /// clip() against the six planes of [lo, hi].
    void clipToBox(const glm::dvec3& lo, const glm::dvec3& hi);

    int size() const { return count_; }
    bool empty() const { return count_ == 0; }
    const glm::dvec3& operator[](int i) const { return points_[i]; }
    double area() const;
    /// Bounds of the vertices; false (lo, hi untouched) when the polygon is empty.
    bool bounds(glm::dvec3& lo, glm::dvec3& hi) const;

private:
    glm::dvec3 points_[maxVertices];
    int count_ = 0;
};

} // namespace lucent
