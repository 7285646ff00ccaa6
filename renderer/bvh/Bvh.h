#pragma once
// A bounding volume hierarchy over one mesh's triangles (a BLAS) in the layout the GPU reads.

#include "BvhNode.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace lucent {

/// One triangle as the builders and traversal see it.
struct BvhTriangle
{
    glm::vec3 v0, v1, v2;
};

/// Allocates node arrays on 64-byte boundaries so sibling pairs share a cache line.
template <typename T>
struct CacheLineAllocator
{
    using value_type = T;
    CacheLineAllocator() = default;
    template <typename U>
    CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
    T* allocate(std::size_t n)
    {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{64}));
    }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{64}); }
    template <typename U>
    bool operator==(const CacheLineAllocator<U>&) const noexcept { return true; }
};

struct Bvh
{
    /// The builders keep every leaf within this many levels of the root (the root is level 0), so
    /// a traversal stack of this many entries never overflows.
    static constexpr std::uint32_t maxDepth = 64;

    /// See GpuBvhNode: [0] root, [1] padding, children in adjacent pairs from index 2.
    std::vector<shared::GpuBvhNode, CacheLineAllocator<shared::GpuBvhNode>> nodes;
    /// Leaves reference ranges of this list; entries are indices into the triangle array the tree
    /// was built over. Pre-splitting may list a triangle in several leaves (never twice in one).
    std::vector<std::uint32_t> triangleRefs;
};

} // namespace lucent
