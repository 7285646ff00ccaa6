#pragma once
// Full sweep SAH: the references are sorted once per axis by centroid (radix sort), every node
// sweeps all three sorted lists both ways to price every split position, and the chosen split
// partitions the other two lists stably, so they stay sorted without sorting again.

#include "BvhBuildThreads.h"
#include "BvhBuildTree.h"
#include "BvhBuilder.h"
#include "BvhReference.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

class SweepSahBuilder
{
public:
    SweepSahBuilder(std::span<const BvhReference> references, const BvhBuildOptions& options,
                    int threads, BvhBuildTree& tree);

    /// Builds into the tree (root at node 0) and returns the triangle at each leaf position.
    std::vector<std::uint32_t> build();

private:
    void buildNode(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::uint32_t depth);
    void makeLeaf(std::uint32_t node, std::uint32_t begin, std::uint32_t end);
    void partition(int axis, std::uint32_t begin, std::uint32_t split, std::uint32_t end);

    std::span<const BvhReference> refs_;
    const BvhBuildOptions& options_;
    BvhBuildThreads threads_;
    BvhBuildTree& tree_;
    std::array<std::vector<std::uint32_t>, 3> sorted_; ///< per axis: reference indices by centroid
    std::vector<std::uint8_t> goesLeft_;               ///< by reference, during a partition
    std::vector<std::uint32_t> scratch_;               ///< by position, during a partition
    std::vector<double> leftArea_;                     ///< by position, during a sweep
};

} // namespace lucent
