#include "BvhStatistics.h"

#include "ConvexPolygon.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

namespace lucent {

namespace {

using Node = shared::GpuBvhNode;

bool isLeaf(const Node& n) { return n.triangleCount > 0; }

double surfaceArea(const glm::dvec3& lo, const glm::dvec3& hi)
{
    const glm::dvec3 d = glm::max(hi - lo, glm::dvec3(0.0));
    return 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

double surfaceArea(const Node& n) { return surfaceArea(glm::dvec3(n.min), glm::dvec3(n.max)); }

bool overlaps(const Node& a, const Node& b)
{
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
           a.min.z <= b.max.z && b.min.z <= a.max.z;
}

/// The tree in preorder: a subtree is the contiguous range [pre, end) of that order, which makes
/// "is this leaf under that node" two comparisons.
struct Preorder
{
    std::vector<std::uint32_t> nodes;      ///< node indices in preorder
    std::vector<std::uint32_t> pre, end;   ///< by node index
    std::vector<std::uint32_t> depth;      ///< by node index
};

Preorder walk(const Bvh& bvh, std::size_t triangleCount)
{
    const std::size_t n = bvh.nodes.size();
    Preorder p;
    p.pre.assign(n, std::numeric_limits<std::uint32_t>::max());
    p.end.assign(n, 0);
    p.depth.assign(n, 0);
    // Explicit stack (trees from bad splits can be thousands deep); second = subtree finished.
    std::vector<std::pair<std::uint32_t, bool>> stack{{0u, false}};
    while (!stack.empty()) {
        auto [i, done] = stack.back();
        stack.pop_back();
        if (done) {
            p.end[i] = std::uint32_t(p.nodes.size());
            continue;
        }
        if (p.pre[i] != std::numeric_limits<std::uint32_t>::max())
            throw std::runtime_error("BVH node " + std::to_string(i) + " is reached twice");
        p.pre[i] = std::uint32_t(p.nodes.size());
        p.nodes.push_back(i);
        stack.push_back({i, true});
        const Node& node = bvh.nodes[i];
        if (isLeaf(node)) {
            if (std::size_t(node.firstChildOrTriangle) + node.triangleCount > bvh.triangleRefs.size())
                throw std::runtime_error("BVH leaf " + std::to_string(i) + " references past the reference list");
            for (std::uint32_t k = 0; k < node.triangleCount; ++k)
                if (bvh.triangleRefs[node.firstChildOrTriangle + k] >= triangleCount)
                    throw std::runtime_error("BVH leaf " + std::to_string(i) + " references a missing triangle");
            continue;
        }
        const std::uint32_t c = node.firstChildOrTriangle;
        if (c < 1 || std::size_t(c) + 1 >= n)
            throw std::runtime_error("BVH node " + std::to_string(i) + " has children out of range");
        p.depth[c] = p.depth[c + 1] = p.depth[i] + 1;
        stack.push_back({c + 1, false});
        stack.push_back({c, false});
    }
    return p;
}

/// For each triangle, the preorder positions of the leaves that reference it (compressed rows).
struct TriangleLeaves
{
    std::vector<std::uint32_t> first; ///< triangle t's positions are at [first[t], first[t + 1])
    std::vector<std::uint32_t> positions;
};

TriangleLeaves leavesOfTriangles(const Bvh& bvh, const Preorder& order, std::size_t triangleCount)
{
    TriangleLeaves tl;
    tl.first.assign(triangleCount + 1, 0);
    for (std::uint32_t i : order.nodes) {
        const Node& n = bvh.nodes[i];
        if (isLeaf(n))
            for (std::uint32_t k = 0; k < n.triangleCount; ++k)
                ++tl.first[bvh.triangleRefs[n.firstChildOrTriangle + k] + 1];
    }
    for (std::size_t t = 0; t < triangleCount; ++t)
        tl.first[t + 1] += tl.first[t];
    tl.positions.resize(tl.first[triangleCount]);
    std::vector<std::uint32_t> fill(tl.first.begin(), tl.first.end() - 1);
    for (std::uint32_t i : order.nodes) {
        const Node& n = bvh.nodes[i];
        if (isLeaf(n))
            for (std::uint32_t k = 0; k < n.triangleCount; ++k)
                tl.positions[fill[bvh.triangleRefs[n.firstChildOrTriangle + k]]++] = order.pre[i];
    }
    return tl;
}

double triangleArea(const BvhTriangle& t)
{
    const glm::dvec3 a(t.v0), b(t.v1), c(t.v2);
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

/// Area of triangle t inside box [lo, hi]: whole or nothing when its bounds decide, else clipped.
double areaInside(const BvhTriangle& t, double wholeArea, const glm::dvec3& lo, const glm::dvec3& hi)
{
    const glm::dvec3 a(t.v0), b(t.v1), c(t.v2);
    const glm::dvec3 tlo = glm::min(a, glm::min(b, c)), thi = glm::max(a, glm::max(b, c));
    if (glm::any(glm::lessThan(thi, lo)) || glm::any(glm::greaterThan(tlo, hi)))
        return 0.0;
    if (glm::all(glm::greaterThanEqual(tlo, lo)) && glm::all(glm::lessThanEqual(thi, hi)))
        return wholeArea;
    ConvexPolygon poly(a, b, c);
    poly.clipToBox(lo, hi);
    return poly.area();
}

/// EPO terms of the nodes at preorder positions handed out by `next`, written into `overlap`
/// (area of foreign triangles inside each node's box, unweighted).
void overlapWorker(const Bvh& bvh, std::span<const BvhTriangle> triangles, const std::vector<double>& areas,
                   const Preorder& order, const TriangleLeaves& tl, std::atomic<std::size_t>& next,
                   std::vector<double>& overlap)
{
    constexpr std::size_t chunk = 32;
    // stamp[t] == node: t was already counted for this node (it may sit in several leaves).
    std::vector<std::uint32_t> stamp(triangles.size(), std::numeric_limits<std::uint32_t>::max());
    std::vector<std::uint32_t> stack;
    const std::size_t total = order.nodes.size();
    for (std::size_t begin = next.fetch_add(chunk); begin < total; begin = next.fetch_add(chunk)) {
        for (std::size_t k = begin; k < std::min(total, begin + chunk); ++k) {
            const std::uint32_t ni = order.nodes[k];
            const Node& n = bvh.nodes[ni];
            const glm::dvec3 lo(n.min), hi(n.max);
            const std::uint32_t subBegin = order.pre[ni], subEnd = order.end[ni];
            double sum = 0.0;
            stack.assign(1, 0u);
            while (!stack.empty()) {
                const std::uint32_t mi = stack.back();
                stack.pop_back();
                const Node& m = bvh.nodes[mi];
                // n's own subtree holds only its own triangles; boxes apart share no area.
                if (mi == ni || !overlaps(m, n))
                    continue;
                if (!isLeaf(m)) {
                    stack.push_back(m.firstChildOrTriangle + 1);
                    stack.push_back(m.firstChildOrTriangle);
                    continue;
                }
                for (std::uint32_t r = 0; r < m.triangleCount; ++r) {
                    const std::uint32_t t = bvh.triangleRefs[m.firstChildOrTriangle + r];
                    if (stamp[t] == ni)
                        continue;
                    stamp[t] = ni;
                    bool inSubtree = false;
                    for (std::uint32_t p = tl.first[t]; p < tl.first[t + 1] && !inSubtree; ++p)
                        inSubtree = tl.positions[p] >= subBegin && tl.positions[p] < subEnd;
                    if (!inSubtree)
                        sum += areaInside(triangles[t], areas[t], lo, hi);
                }
            }
            overlap[k] = sum;
        }
    }
}

} // namespace

BvhStatistics BvhStatistics::compute(const Bvh& bvh, std::span<const BvhTriangle> triangles, float traversalCost,
                                     float triangleCost, int threads)
{
    BvhStatistics s;
    s.traversalCost = traversalCost;
    s.triangleCost = triangleCost;
    s.triangles = triangles.size();
    s.bytesPerTriangle = triangles.empty() ? 0.0
                                           : double(bvh.nodes.size() * sizeof(Node) +
                                                    bvh.triangleRefs.size() * sizeof(std::uint32_t)) /
                                                 double(triangles.size());
    // An empty tree: no nodes, or a root that is neither a leaf nor has children.
    if (bvh.nodes.empty() || (!isLeaf(bvh.nodes[0]) && bvh.nodes[0].firstChildOrTriangle == 0))
        return s;

    const Preorder order = walk(bvh, triangles.size());
    const double rootArea = surfaceArea(bvh.nodes[0]);
    // A root box without area (all triangles in one point or on one line): every ray that hits
    // the root hits every node, so each node's relative area is 1.
    auto relativeArea = [&](const Node& n) { return rootArea > 0.0 ? surfaceArea(n) / rootArea : 1.0; };
    s.nodes = order.nodes.size();
    for (std::uint32_t i : order.nodes) {
        const Node& n = bvh.nodes[i];
        if (isLeaf(n)) {
            ++s.leaves;
            s.references += n.triangleCount;
            s.maxLeafSize = std::max(s.maxLeafSize, n.triangleCount);
            s.maxDepth = std::max(s.maxDepth, order.depth[i]);
            s.sahLeaves += double(triangleCost) * n.triangleCount * relativeArea(n);
        } else {
            s.sahInterior += double(traversalCost) * relativeArea(n);
        }
    }
    s.sah = s.sahInterior + s.sahLeaves;
    s.traversalStack = s.maxDepth;
    s.meanLeafSize = s.leaves ? double(s.references) / double(s.leaves) : 0.0;

    const TriangleLeaves tl = leavesOfTriangles(bvh, order, triangles.size());
    std::vector<double> areas(triangles.size(), 0.0);
    double totalArea = 0.0;
    for (std::size_t t = 0; t < triangles.size(); ++t)
        if (tl.first[t + 1] > tl.first[t]) {
            ++s.referencedTriangles;
            areas[t] = triangleArea(triangles[t]);
            totalArea += areas[t];
        }
    if (!(totalArea > 0.0))
        return s;

    std::vector<double> overlap(order.nodes.size(), 0.0);
    std::atomic<std::size_t> next{0};
    int workers = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
    workers = int(std::min<std::size_t>(std::size_t(workers), (order.nodes.size() + 31) / 32));
    std::vector<std::thread> pool;
    for (int w = 1; w < workers; ++w)
        pool.emplace_back([&] { overlapWorker(bvh, triangles, areas, order, tl, next, overlap); });
    overlapWorker(bvh, triangles, areas, order, tl, next, overlap);
    for (std::thread& t : pool)
        t.join();
    // Summed in preorder, not in the order threads finish: the same tree gives the same figure.
    double epo = 0.0;
    for (std::size_t k = 0; k < order.nodes.size(); ++k) {
        const Node& n = bvh.nodes[order.nodes[k]];
        const double weight = isLeaf(n) ? double(triangleCost) * n.triangleCount : double(traversalCost);
        epo += weight * overlap[k];
    }
    s.epo = epo / totalArea;
    return s;
}

std::string BvhStatistics::describe() const
{
    char buf[1600];
    std::snprintf(buf, sizeof buf,
                  "SAH cost %.4f = C_t * sum_interior SA(n)/SA(root) [%.4f] + C_i * sum_leaves N(n)*SA(n)/SA(root) "
                  "[%.4f], C_t = %g, C_i = %g\n"
                  "EPO %.4f = sum_n C(n) * A(triangles outside n's subtree, clipped to n's box) / A(all triangles), "
                  "C(n) = C_t (interior) or C_i * N(n) (leaf)\n"
                  "nodes %zu, leaves %zu, max depth %u, traversal stack %u entries\n"
                  "triangles %zu (%zu referenced), references %zu, leaf size mean %.2f max %u\n"
                  "bytes per triangle %.2f (32-byte nodes + 4-byte references)",
                  sah, sahInterior, sahLeaves, double(traversalCost), double(triangleCost), epo, nodes, leaves,
                  maxDepth, traversalStack, triangles, referencedTriangles, references, meanLeafSize, maxLeafSize,
                  bytesPerTriangle);
    return buf;
}

} // namespace lucent
