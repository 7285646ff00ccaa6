#include "SweepSahBuilder.h"

#include "BvhBox.h"
#include "RadixSort.h"

#include <cstdlib>
#include <future>

namespace lucent {

namespace {
/// Below this many references a subtree is not worth a thread of its own.
constexpr std::uint32_t kParallelSubtree = 4096;
} // namespace

SweepSahBuilder::SweepSahBuilder(std::span<const BvhReference> references, const BvhBuildOptions& options,
                                 int threads, BvhBuildTree& tree)
    : refs_(references), options_(options), threads_(threads), tree_(tree)
{
}

std::vector<std::uint32_t> SweepSahBuilder::build()
{
    const std::size_t n = refs_.size();
    auto sortAxis = [&](int axis) {
        std::vector<float> keys(n);
        for (std::size_t i = 0; i < n; ++i)
            keys[i] = refs_[i].centroid()[axis];
        sorted_[axis] = radixSortByKey(keys);
    };
    // The three sorts are independent; with two or more threads one of them runs beside.
    threads_.runPair(n >= kParallelSubtree, [&] { sortAxis(0); }, [&] {
        sortAxis(1);
        sortAxis(2);
    });
    goesLeft_.assign(n, 0);
    scratch_.resize(n);
    leftArea_.resize(n);

    buildNode(0, 0, std::uint32_t(n), 0);

    std::vector<std::uint32_t> triangleAt(n);
    for (std::size_t i = 0; i < n; ++i)
        triangleAt[i] = refs_[sorted_[0][i]].triangle;
    return triangleAt;
}

void SweepSahBuilder::makeLeaf(std::uint32_t node, std::uint32_t begin, std::uint32_t end)
{
    shared::GpuBvhNode& out = tree_.node(node);
    out.firstChildOrTriangle = begin;
    out.triangleCount = end - begin;
}

void SweepSahBuilder::buildNode(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                                std::uint32_t depth)
{
    const std::uint32_t n = end - begin;
    BvhBox box;
    for (std::uint32_t i = begin; i < end; ++i)
        box.grow(refs_[sorted_[0][i]]);
    tree_.node(node).min = box.min;
    tree_.node(node).max = box.max;
    if (n == 1) {
        makeLeaf(node, begin, end);
        return;
    }

    int bestAxis = -1;
    std::uint32_t bestSplit = begin + n / 2; // first position of the right child
    if (!bvhMustSplitAtMedian(depth, n)) {
        // Sum of (child half area * child count); ties go to the split nearer the middle, which
        // keeps flat or point-like clusters (zero areas everywhere) balanced.
        double bestCost = INFINITY;
        std::uint32_t bestImbalance = ~0u;
        for (int axis = 0; axis < 3; ++axis) {
            const std::uint32_t* ids = sorted_[axis].data();
            BvhBox left;
            for (std::uint32_t i = begin; i + 1 < end; ++i) {
                left.grow(refs_[ids[i]]);
                leftArea_[i] = left.halfArea();
            }
            BvhBox right;
            for (std::uint32_t i = end - 1; i > begin; --i) {
                right.grow(refs_[ids[i]]);
                std::uint32_t nl = i - begin, nr = end - i;
                double cost = leftArea_[i - 1] * nl + right.halfArea() * nr;
                std::uint32_t imbalance = nl > nr ? nl - nr : nr - nl;
                if (cost < bestCost || (cost == bestCost && imbalance < bestImbalance)) {
                    bestCost = cost;
                    bestImbalance = imbalance;
                    bestAxis = axis;
                    bestSplit = i;
                }
            }
        }
        const double area = box.halfArea();
        const double ct = options_.traversalCost, ci = options_.triangleCost;
        const double splitCost = area > 0.0 ? ct + ci * bestCost / area : ct + ci * n;
        if (n <= options_.maxLeafTriangles && ci * n <= splitCost) {
            makeLeaf(node, begin, end);
            return;
        }
    } else if (n <= options_.maxLeafTriangles) {
        makeLeaf(node, begin, end);
        return;
    }
    if (bestAxis < 0) { // median split: along the box's longest axis
        glm::vec3 e = box.max - box.min;
        bestAxis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    }

    partition(bestAxis, begin, bestSplit, end);
    const std::uint32_t pair = tree_.allocatePair();
    shared::GpuBvhNode& out = tree_.node(node);
    out.firstChildOrTriangle = pair;
    out.triangleCount = 0;
    const bool big = bestSplit - begin >= kParallelSubtree && end - bestSplit >= kParallelSubtree;
    threads_.runPair(
        big, [&] { buildNode(pair, begin, bestSplit, depth + 1); },
        [&] { buildNode(pair + 1, bestSplit, end, depth + 1); });
}

void SweepSahBuilder::partition(int axis, std::uint32_t begin, std::uint32_t split, std::uint32_t end)
{
    const std::uint32_t* chosen = sorted_[axis].data();
    for (std::uint32_t i = begin; i < end; ++i)
        goesLeft_[chosen[i]] = i < split;
    for (int other = 0; other < 3; ++other) {
        if (other == axis)
            continue;
        std::uint32_t* ids = sorted_[other].data();
        std::uint32_t l = begin, r = begin;
        for (std::uint32_t i = begin; i < end; ++i) {
            std::uint32_t id = ids[i];
            if (goesLeft_[id])
                ids[l++] = id;
            else
                scratch_[r++] = id;
        }
        std::copy(scratch_.begin() + begin, scratch_.begin() + r, ids + l);
    }
}

} // namespace lucent
