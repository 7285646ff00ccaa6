#pragma once
// The tree while the builders fill it: GpuBvhNodes in pairs allocated by an atomic counter, so
// subtrees built in parallel interleave. compact() then writes the final Bvh in depth-first order,
// which depends only on the tree's shape (deterministic), and drops duplicate references within
// each leaf (pieces of one pre-split triangle).

#include "Bvh.h"

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

class BvhBuildTree
{
public:
    /// Room for a tree over `references` leaf entries (at most 2n-1 nodes plus the padding).
    explicit BvhBuildTree(std::size_t references);

    /// Index of a new (left, right) pair; the right child is the index + 1.
    std::uint32_t allocatePair() { return next_.fetch_add(2, std::memory_order_relaxed); }
    shared::GpuBvhNode& node(std::uint32_t index) { return nodes_[index]; }

    /// Leaves here hold positions into `triangleAt` (the builder's final reference order).
    Bvh compact(std::span<const std::uint32_t> triangleAt) const;

private:
    std::vector<shared::GpuBvhNode> nodes_;
    std::atomic<std::uint32_t> next_{2};
};

} // namespace lucent
