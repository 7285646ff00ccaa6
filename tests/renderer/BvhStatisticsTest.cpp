// BvhStatistics on hand-built trees whose SAH and EPO follow on paper, and its EPO on random
// trees against a brute-force loop over every node and every triangle.
#include "bvh/BvhStatistics.h"
#include "bvh/ConvexPolygon.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

using namespace lucent;
using shared::GpuBvhNode;

namespace {

GpuBvhNode boxOf(std::span<const BvhTriangle> tris, std::span<const std::uint32_t> refs)
{
    GpuBvhNode n{glm::vec3(INFINITY), 0u, glm::vec3(-INFINITY), 0u};
    for (std::uint32_t r : refs)
        for (const glm::vec3& v : {tris[r].v0, tris[r].v1, tris[r].v2}) {
            n.min = glm::min(n.min, v);
            n.max = glm::max(n.max, v);
        }
    return n;
}

GpuBvhNode leaf(glm::vec3 lo, glm::vec3 hi, std::uint32_t first, std::uint32_t count)
{
    return GpuBvhNode{lo, first, hi, count};
}

GpuBvhNode interior(glm::vec3 lo, glm::vec3 hi, std::uint32_t left) { return GpuBvhNode{lo, left, hi, 0u}; }

const GpuBvhNode padding{glm::vec3(0.0f), 0u, glm::vec3(0.0f), 0u};

/// Root over two leaves holding one triangle each, boxes fitted to the triangles.
Bvh twoLeaves(const std::vector<BvhTriangle>& tris)
{
    Bvh bvh;
    std::uint32_t r0 = 0, r1 = 1;
    GpuBvhNode a = boxOf(tris, {&r0, 1}), b = boxOf(tris, {&r1, 1});
    bvh.nodes = {interior(glm::min(a.min, b.min), glm::max(a.max, b.max), 2), padding,
                 leaf(a.min, a.max, 0, 1), leaf(b.min, b.max, 1, 1)};
    bvh.triangleRefs = {0, 1};
    return bvh;
}

/// A median-split tree over `refs` (leaves of up to two), appended in the GpuBvhNode layout.
void buildMedian(const std::vector<BvhTriangle>& tris, std::vector<std::uint32_t> refs, Bvh& bvh, std::uint32_t at,
                 int axis)
{
    GpuBvhNode box = boxOf(tris, refs);
    if (refs.size() <= 2) {
        bvh.nodes[at] = leaf(box.min, box.max, std::uint32_t(bvh.triangleRefs.size()), std::uint32_t(refs.size()));
        bvh.triangleRefs.insert(bvh.triangleRefs.end(), refs.begin(), refs.end());
        return;
    }
    auto centre = [&](std::uint32_t r) { return (tris[r].v0 + tris[r].v1 + tris[r].v2)[axis]; };
    std::sort(refs.begin(), refs.end(), [&](auto a, auto b) { return centre(a) < centre(b); });
    const std::uint32_t left = std::uint32_t(bvh.nodes.size());
    bvh.nodes[at] = interior(box.min, box.max, left);
    bvh.nodes.resize(bvh.nodes.size() + 2);
    std::vector<std::uint32_t> lo(refs.begin(), refs.begin() + refs.size() / 2), hi(refs.begin() + refs.size() / 2, refs.end());
    buildMedian(tris, lo, bvh, left, (axis + 1) % 3);
    buildMedian(tris, hi, bvh, left + 1, (axis + 1) % 3);
}

/// EPO by definition: every node against every triangle, no culling.
double bruteForceEpo(const Bvh& bvh, const std::vector<BvhTriangle>& tris, float ct, float ci)
{
    std::vector<std::vector<std::uint32_t>> subtree(bvh.nodes.size());
    auto collect = [&](auto&& self, std::uint32_t i) -> std::vector<std::uint32_t> {
        const GpuBvhNode& n = bvh.nodes[i];
        std::vector<std::uint32_t> out;
        if (n.triangleCount > 0)
            out.assign(bvh.triangleRefs.begin() + n.firstChildOrTriangle,
                       bvh.triangleRefs.begin() + n.firstChildOrTriangle + n.triangleCount);
        else
            for (std::uint32_t c : {n.firstChildOrTriangle, n.firstChildOrTriangle + 1}) {
                auto s = self(self, c);
                out.insert(out.end(), s.begin(), s.end());
            }
        subtree[i] = out;
        return out;
    };
    collect(collect, 0);
    double total = 0.0, epo = 0.0;
    for (const BvhTriangle& t : tris)
        total += ConvexPolygon(t.v0, t.v1, t.v2).area();
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        if (i == 1)
            continue; // padding
        const GpuBvhNode& n = bvh.nodes[i];
        for (std::uint32_t t = 0; t < tris.size(); ++t) {
            if (std::find(subtree[i].begin(), subtree[i].end(), t) != subtree[i].end())
                continue;
            ConvexPolygon p(tris[t].v0, tris[t].v1, tris[t].v2);
            p.clipToBox(n.min, n.max);
            epo += (n.triangleCount > 0 ? ci * n.triangleCount : ct) * p.area();
        }
    }
    return epo / total;
}

} // namespace

class BvhStatisticsTest : public QObject
{
    Q_OBJECT
private slots:
    void polygonClipsExactly()
    {
        // The unit right triangle cut at x = 0.5 keeps a triangle of area 1/8 on the right and a
        // trapezoid of 3/8 on the left.
        const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
        ConvexPolygon right(a, b, c), left(a, b, c);
        right.clip(0, 0.5, false);
        left.clip(0, 0.5, true);
        QCOMPARE(right.size(), 3);
        QCOMPARE(left.size(), 4);
        QVERIFY(std::abs(right.area() - 0.125) < 1e-12);
        QVERIFY(std::abs(left.area() - 0.375) < 1e-12);
        glm::dvec3 lo, hi;
        QVERIFY(right.bounds(lo, hi));
        QCOMPARE(lo, glm::dvec3(0.5, 0, 0));
        QCOMPARE(hi, glm::dvec3(1, 0.5, 0));
        // A box missing the triangle leaves nothing; one containing it leaves it whole.
        ConvexPolygon gone(a, b, c);
        gone.clipToBox(glm::dvec3(0.6, 0.6, -1), glm::dvec3(2, 2, 1));
        QVERIFY(gone.empty());
        QCOMPARE(gone.area(), 0.0);
        ConvexPolygon whole(a, b, c);
        whole.clipToBox(glm::dvec3(0, 0, 0), glm::dvec3(1, 1, 0));
        QVERIFY(std::abs(whole.area() - 0.5) < 1e-12);
    }

    void separateTrianglesHaveNoOverlap()
    {
        // Two unit triangles 3 apart in z = 0: root box 4 x 1 (area 8), leaf boxes 1 x 1 (area 2).
        std::vector<BvhTriangle> tris{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{3, 0, 0}, {4, 0, 0}, {3, 1, 0}}};
        Bvh bvh = twoLeaves(tris);
        BvhStatistics s = BvhStatistics::compute(bvh, tris, 1.2f, 1.0f);
        QVERIFY(std::abs(s.sah - (1.2 + 2.0 * 2.0 / 8.0)) < 1e-6);
        QVERIFY(std::abs(s.sahInterior - 1.2) < 1e-6);
        QCOMPARE(s.epo, 0.0);
        QCOMPARE(s.nodes, std::size_t(3));
        QCOMPARE(s.leaves, std::size_t(2));
        QCOMPARE(s.references, std::size_t(2));
        QCOMPARE(s.maxDepth, 1u);
        QCOMPARE(s.traversalStack, 1u);
        QCOMPARE(s.maxLeafSize, 1u);
        QCOMPARE(s.meanLeafSize, 1.0);
        QCOMPARE(s.bytesPerTriangle, (4 * 32 + 2 * 4) / 2.0);
        const std::string text = s.describe();
        QVERIFY2(text.find("C_t = 1.2, C_i = 1") != std::string::npos, text.c_str());
        QVERIFY2(text.find("SA(n)/SA(root)") != std::string::npos, text.c_str());
    }

    void overlappingTrianglesCountTheClippedArea()
    {
        // T0 slants through the cube [0,2]^3 (its box); T1 lies in z = 1 with box [1,5]^2 x {1}.
        // T1 inside T0's box is the square [1,2]^2 (area 1); T0 meets T1's flat box only in a
        // segment (area 0). Areas: T0 = 2*sqrt(3), T1 = 8.
        std::vector<BvhTriangle> tris{{{0, 0, 0}, {2, 0, 2}, {0, 2, 2}}, {{1, 1, 1}, {5, 1, 1}, {1, 5, 1}}};
        Bvh bvh = twoLeaves(tris);
        const float ct = 1.5f, ci = 2.0f;
        BvhStatistics s = BvhStatistics::compute(bvh, tris, ct, ci);
        QVERIFY2(std::abs(s.epo - ci * 1.0 / (8.0 + 2.0 * std::sqrt(3.0))) < 1e-9, std::to_string(s.epo).c_str());
        // Root [0,5]^2 x [0,2]: area 90; leaves 24 (the cube) and 32 (the flat square, both sides).
        QVERIFY(std::abs(s.sah - (ct + ci * (24.0 + 32.0) / 90.0)) < 1e-6);
    }

    void splitReferencesCountOnceAndInTheirSubtree()
    {
        // T1 (area 8) is split: the left leaf holds T0 and all of T1, the right leaf a fragment of
        // T1 with box [0.5,4] x [0,2] x {0}. Foreign to the right leaf is only T0, whose part at
        // x >= 0.5 has area 1/8; T1's reference in the left leaf must not count against it.
        std::vector<BvhTriangle> tris{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}}};
        Bvh bvh;
        bvh.nodes = {interior({0, 0, 0}, {4, 4, 0}, 2), padding, leaf({0, 0, 0}, {4, 4, 0}, 0, 2),
                     leaf({0.5f, 0, 0}, {4, 2, 0}, 2, 1)};
        bvh.triangleRefs = {0, 1, 1};
        BvhStatistics s = BvhStatistics::compute(bvh, tris, 1.0f, 1.0f);
        QCOMPARE(s.references, std::size_t(3));
        QCOMPARE(s.referencedTriangles, std::size_t(2));
        QVERIFY2(std::abs(s.epo - 0.125 / 8.5) < 1e-9, std::to_string(s.epo).c_str());
        QCOMPARE(s.maxLeafSize, 2u);
        QCOMPARE(s.meanLeafSize, 1.5);
    }

    void aTriangleInTwoForeignLeavesCountsOnce()
    {
        // T1 (area 8) is split at x = 2 into two leaves under R; T0 (area 2) lies on it. T0's leaf
        // box [1,3] x [0,2] overlaps both fragments' leaves, and T1 inside it has area 3.5 (once,
        // not once per reference). Against T0: R0 ([0,2] x [0,4]) holds 1.5 of it, R1 ([2,4] x
        // [0,2]) 0.5, R all 2. Total area 10: EPO = (3.5 + 1.5 + 0.5 + 2) / 10.
        std::vector<BvhTriangle> tris{{{1, 0, 0}, {3, 0, 0}, {1, 2, 0}}, {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}}};
        Bvh bvh;
        bvh.nodes = {interior({0, 0, 0}, {4, 4, 0}, 2), padding,     leaf({1, 0, 0}, {3, 2, 0}, 0, 1),
                     interior({0, 0, 0}, {4, 4, 0}, 4), leaf({0, 0, 0}, {2, 4, 0}, 1, 1),
                     leaf({2, 0, 0}, {4, 2, 0}, 2, 1)};
        bvh.triangleRefs = {0, 1, 1};
        BvhStatistics s = BvhStatistics::compute(bvh, tris, 1.0f, 1.0f);
        QVERIFY2(std::abs(s.epo - 0.75) < 1e-9, std::to_string(s.epo).c_str());
        // Flat boxes, area 2 * dx * dy: interior 32 + 32, leaves 8 + 16 + 8, root 32.
        QVERIFY(std::abs(s.sah - 3.0) < 1e-9);
        QCOMPARE(s.maxDepth, 2u);
        QCOMPARE(s.nodes, std::size_t(5));
    }

    void epoMatchesBruteForceOnRandomTrees()
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> pos(0.0f, 10.0f), off(-1.5f, 1.5f);
        for (int round = 0; round < 3; ++round) {
            std::vector<BvhTriangle> tris;
            for (int i = 0; i < 300; ++i) {
                glm::vec3 c(pos(rng), pos(rng), pos(rng));
                tris.push_back({c, c + glm::vec3(off(rng), off(rng), off(rng)), c + glm::vec3(off(rng), off(rng), off(rng))});
            }
            Bvh bvh;
            bvh.nodes.resize(2);
            bvh.nodes[1] = padding;
            std::vector<std::uint32_t> all(tris.size());
            std::iota(all.begin(), all.end(), 0u);
            buildMedian(tris, all, bvh, 0, round);
            for (float ct : {1.0f, 0.3f}) {
                BvhStatistics s = BvhStatistics::compute(bvh, tris, ct, 1.0f, 2);
                const double expected = bruteForceEpo(bvh, tris, ct, 1.0f);
                QVERIFY2(expected > 0.1, std::to_string(expected).c_str()); // the case is not trivial
                QVERIFY2(std::abs(s.epo - expected) < 1e-9 * expected,
                         (std::to_string(s.epo) + " vs " + std::to_string(expected)).c_str());
                // Threads change nothing.
                QCOMPARE(BvhStatistics::compute(bvh, tris, ct, 1.0f, 1).epo, s.epo);
            }
            BvhStatistics s = BvhStatistics::compute(bvh, tris, 1.0f, 1.0f);
            // Halving 300 down to at most 2 per leaf: 300, 150, 75, 37|38, ... gives 172 leaves,
            // the deepest 8 levels down (the ceil side: 150, 75, 38, 19, 10, 5, 3, 2).
            QCOMPARE(s.leaves, std::size_t(172));
            QCOMPARE(s.nodes, 2 * s.leaves - 1);
            QCOMPARE(s.references, std::size_t(300));
            QCOMPARE(s.maxDepth, 8u);
        }
    }

    void emptyAndMalformedTrees()
    {
        std::vector<BvhTriangle> tris{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
        BvhStatistics empty = BvhStatistics::compute(Bvh{}, tris, 1.0f, 1.0f);
        QCOMPARE(empty.nodes, std::size_t(0));
        QCOMPARE(empty.sah, 0.0);

        Bvh single;
        single.nodes = {leaf({0, 0, 0}, {1, 1, 0}, 0, 1), padding};
        single.triangleRefs = {0};
        BvhStatistics one = BvhStatistics::compute(single, tris, 1.0f, 2.0f);
        QCOMPARE(one.sah, 2.0); // one leaf of one triangle, area ratio 1
        QCOMPARE(one.maxDepth, 0u);
        QCOMPARE(one.epo, 0.0);

        Bvh badChild;
        badChild.nodes = {interior({0, 0, 0}, {1, 1, 0}, 2), padding};
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, BvhStatistics::compute(badChild, tris, 1.0f, 1.0f));
        Bvh badRef = single;
        badRef.triangleRefs = {5};
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, BvhStatistics::compute(badRef, tris, 1.0f, 1.0f));
        Bvh cycle;
        cycle.nodes = {interior({0, 0, 0}, {1, 1, 0}, 2), padding, interior({0, 0, 0}, {1, 1, 0}, 2),
                       leaf({0, 0, 0}, {1, 1, 0}, 0, 1)};
        cycle.triangleRefs = {0};
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, BvhStatistics::compute(cycle, tris, 1.0f, 1.0f));
    }
};

QTEST_GUILESS_MAIN(BvhStatisticsTest)
#include "BvhStatisticsTest.moc"
