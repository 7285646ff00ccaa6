#include "BinnedSahBuilder.h"

#include "BvhBox.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace lucent {

namespace {
constexpr int kBins = 32;
constexpr std::uint32_t kParallelSubtree = 4096;

struct Bin
{
    BvhBox box;
    std::uint32_t count = 0;
};
} // namespace

BinnedSahBuilder::BinnedSahBuilder(std::span<const BvhReference> references, const BvhBuildOptions& options,
                                   int threads, BvhBuildTree& tree)
    : refs_(references), options_(options), threads_(threads), tree_(tree)
{
}

std::vector<std::uint32_t> BinnedSahBuilder::build()
{
    const std::size_t n = refs_.size();
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0u);
    centroids_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        centroids_[i] = refs_[i].centroid();

    buildNode(0, 0, std::uint32_t(n), 0);

    std::vector<std::uint32_t> triangleAt(n);
    for (std::size_t i = 0; i < n; ++i)
        triangleAt[i] = refs_[order_[i]].triangle;
    return triangleAt;
}

void BinnedSahBuilder::buildNode(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                                 std::uint32_t depth)
{
    const std::uint32_t n = end - begin;
    BvhBox box, centres;
    for (std::uint32_t i = begin; i < end; ++i) {
        box.grow(refs_[order_[i]]);
        centres.grow(centroids_[order_[i]]);
    }
    shared::GpuBvhNode& self = tree_.node(node);
    self.min = box.min;
    self.max = box.max;
    auto leaf = [&] {
        self.firstChildOrTriangle = begin;
        self.triangleCount = n;
    };
    if (n == 1) {
        leaf();
        return;
    }

    // Bin index of a centroid along an axis; the scale is computed in double so that extents
    // near the float range do not overflow.
    std::array<double, 3> scale{};
    const glm::vec3 lo = centres.min;
    for (int a = 0; a < 3; ++a) {
        double extent = double(centres.max[a]) - lo[a];
        scale[a] = extent > 0.0 ? kBins / extent : 0.0;
    }
    auto binOf = [&](int axis, float c) {
        int b = int((double(c) - lo[axis]) * scale[axis]);
        return std::clamp(b, 0, kBins - 1);
    };

    int bestAxis = -1, bestBin = 0;
    if (!bvhMustSplitAtMedian(depth, n)) {
        std::array<std::array<Bin, kBins>, 3> bins{};
        for (std::uint32_t i = begin; i < end; ++i) {
            const BvhReference& r = refs_[order_[i]];
            const glm::vec3 c = centroids_[order_[i]];
            for (int a = 0; a < 3; ++a) {
                if (scale[a] == 0.0)
                    continue;
                Bin& b = bins[a][binOf(a, c[a])];
                b.box.grow(r);
                ++b.count;
            }
        }
        double bestCost = INFINITY;
        for (int a = 0; a < 3; ++a) {
            if (scale[a] == 0.0)
                continue;
            std::array<double, kBins> leftArea{};
            std::array<std::uint32_t, kBins> leftCount{};
            BvhBox acc;
            std::uint32_t count = 0;
            for (int b = 0; b < kBins - 1; ++b) {
                acc.grow(bins[a][b].box);
                count += bins[a][b].count;
                leftArea[b] = acc.halfArea();
                leftCount[b] = count;
            }
            acc = {};
            count = 0;
            for (int b = kBins - 1; b > 0; --b) {
                acc.grow(bins[a][b].box);
                count += bins[a][b].count;
                std::uint32_t nl = leftCount[b - 1];
                if (nl == 0 || count == 0)
                    continue;
                double cost = leftArea[b - 1] * nl + acc.halfArea() * count;
                if (cost < bestCost) {
                    bestCost = cost;
                    bestAxis = a;
                    bestBin = b;
                }
            }
        }
        const double area = box.halfArea();
        const double ct = options_.traversalCost, ci = options_.triangleCost;
        const double splitCost = bestAxis < 0 ? INFINITY : (area > 0.0 ? ct + ci * bestCost / area : ct + ci * n);
        if (n <= options_.maxLeafTriangles && ci * n <= splitCost) {
            leaf();
            return;
        }
    } else if (n <= options_.maxLeafTriangles) {
        leaf();
        return;
    }

    std::uint32_t split;
    if (bestAxis >= 0) {
        auto mid = std::partition(order_.begin() + begin, order_.begin() + end, [&](std::uint32_t id) {
            return binOf(bestAxis, centroids_[id][bestAxis]) < bestBin;
        });
        split = std::uint32_t(mid - order_.begin());
    } else {
        // Median split along the longest centroid axis (ties by index: deterministic); with all
        // centroids equal any halving is as good as another.
        glm::vec3 e = centres.max - centres.min;
        int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
        split = begin + n / 2;
        std::nth_element(order_.begin() + begin, order_.begin() + split, order_.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) {
                             float ca = centroids_[a][axis], cb = centroids_[b][axis];
                             return ca < cb || (ca == cb && a < b);
                         });
    }

    const std::uint32_t pair = tree_.allocatePair();
    self.firstChildOrTriangle = pair;
    self.triangleCount = 0;
    const bool big = split - begin >= kParallelSubtree && end - split >= kParallelSubtree;
    threads_.runPair(
        big, [&] { buildNode(pair, begin, split, depth + 1); },
        [&] { buildNode(pair + 1, split, end, depth + 1); });
}

} // namespace lucent
