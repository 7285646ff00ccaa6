#pragma once
// Builds a Bvh (one BLAS) over a triangle list: the quality switch picks binned SAH, full sweep
// SAH, or sweep SAH over pre-split references. Builds are deterministic: the same input gives
// byte-identical nodes and references whatever the thread timing.

#include "Bvh.h"

#include <cstddef>
#include <cstdint>
#include <span>

namespace lucent {

enum class BvhQuality {
    Fast,   ///< binned SAH (32 bins per axis)
    Medium, ///< full sweep SAH over the primitive boxes
    High,   ///< sweep SAH over references pre-split in the manner of Karras & Aila 2013, then
            ///< optimised by reinsertion
};

struct BvhBuildOptions
{
    BvhQuality quality = BvhQuality::High;
    int threads = 0;          ///< 0: std::thread::hardware_concurrency()
    float splitBudget = 0.3f; ///< extra references from pre-splitting, as a fraction of the triangles
    bool allowSplits = true;  ///< false for meshes that are refitted (skinned, morphed)
    /// High: after the build, move subtrees where they cost less (BvhReinsertionOptimizer).
    bool reinsertion = true;
    std::uint32_t maxLeafTriangles = 8;
    float traversalCost = 1.0f; ///< SAH cost of visiting an interior node
    float triangleCost = 1.0f;  ///< SAH cost of one ray/triangle test
};

struct BvhBuildReport
{
    std::size_t inputTriangles = 0;
    std::size_t excludedTriangles = 0; ///< with a NaN or infinite coordinate: in no leaf
    std::size_t references = 0;        ///< leaf entries the build sorted, after pre-splitting
    double buildMilliseconds = 0;
    /// High with reinsertion: interior SAH area (over the root's) before and after it.
    double interiorAreaBeforeReinsertion = 0, interiorAreaAfterReinsertion = 0;
};

/// An empty (or all-excluded) input gives a root whose box is inverted (min > max), so no ray
/// enters it, followed by the padding node.
Bvh buildBvh(std::span<const BvhTriangle> triangles, const BvhBuildOptions& options = {},
             BvhBuildReport* report = nullptr);

} // namespace lucent
