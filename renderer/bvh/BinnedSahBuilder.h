#pragma once
// Binned SAH (the Fast quality): centroids are binned into 32 slabs per axis and only the bin
// boundaries are priced; one in-place partition per node.

#include "BvhBuildThreads.h"
#include "BvhBuildTree.h"
#include "BvhBuilder.h"
#include "BvhReference.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

class BinnedSahBuilder
{
public:
    BinnedSahBuilder(std::span<const BvhReference> references, const BvhBuildOptions& options,
                     int threads, BvhBuildTree& tree);

    /// Builds into the tree (root at node 0) and returns the triangle at each leaf position.
    std::vector<std::uint32_t> build();

private:
    void buildNode(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::uint32_t depth);

    std::span<const BvhReference> refs_;
    const BvhBuildOptions& options_;
    BvhBuildThreads threads_;
    BvhBuildTree& tree_;
    std::vector<std::uint32_t> order_; ///< reference indices; each node owns a range
    std::vector<glm::vec3> centroids_; ///< by reference
};

} // namespace lucent
