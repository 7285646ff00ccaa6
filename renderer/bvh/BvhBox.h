#pragma once
// An axis-aligned box as the builders grow it, with the SAH's surface area in double precision
// (finite float boxes near the float range would overflow a float area).

#include "Bvh.h"
#include "BvhReference.h"

#include <glm/glm.hpp>

#include <bit>
#include <cfloat>
#include <cstdint>

namespace lucent {

struct BvhBox
{
    glm::vec3 min{FLT_MAX};
    glm::vec3 max{-FLT_MAX};

    void grow(const BvhReference& r)
    {
        min = glm::min(min, r.min);
        max = glm::max(max, r.max);
    }
    void grow(const BvhBox& b)
    {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    void grow(glm::vec3 p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    /// Half the surface area (the SAH only compares ratios); 0 for an empty box.
    double halfArea() const
    {
        if (empty())
            return 0.0;
        double x = double(max.x) - min.x, y = double(max.y) - min.y, z = double(max.z) - min.z;
        return x * y + y * z + z * x;
    }
};

/// The builders keep every tree within Bvh::maxDepth levels, the traversal's fixed stack: a node
/// at `depth` whose median splits could no longer finish in time is split at the median.
inline bool bvhMustSplitAtMedian(std::uint32_t depth, std::uint32_t count)
{
    std::uint32_t levelsForMedian = std::uint32_t(std::bit_width(count - 1)); // ceil(log2(count))
    return depth + levelsForMedian + 4 >= Bvh::maxDepth;
}

} // namespace lucent
