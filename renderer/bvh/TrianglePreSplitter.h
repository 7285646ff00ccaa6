#pragma once
// Early split clipping in the manner of Karras & Aila 2013 ("Fast Parallel Construction of
// High-Quality Bounding Volume Hierarchies"): before the build, triangles that fill their boxes
// badly are cut into several references along the planes of the scene box's spatial-median grid,
// each reference bounding the exact piece of the triangle on its side of the planes.

#include "Bvh.h"
#include "BvhBox.h"
#include "BvhReference.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

class TrianglePreSplitter
{
public:
    /// `triangles` indexed by the entries of `valid` (all finite); `budget` is the number of
    /// extra references allowed as a fraction of valid.size().
    TrianglePreSplitter(std::span<const BvhTriangle> triangles, std::span<const std::uint32_t> valid,
                        float budget);

    std::vector<BvhReference> references() const;

private:
    /// The coarsest grid plane strictly inside `box` (ties: the longer axis); level 0 is none.
    struct Plane
    {
        int axis = 0;
        int level = 0;
        float position = 0.0f;
    };
    Plane bestPlane(const BvhBox& box) const;
    void split(const BvhTriangle& t, std::uint32_t index, const BvhBox& box, std::uint32_t splits,
               std::vector<BvhReference>& out) const;

    std::span<const BvhTriangle> triangles_;
    std::span<const std::uint32_t> valid_;
    float budget_;
    BvhBox scene_;
};

} // namespace lucent
