// The reinsertion optimizer (High quality) lowers the SAH of real trees without touching their
// leaves, keeps every box tight and the tree within the traversal stack, and is deterministic.
// (That High trees answer rays like brute force is test_bvh's job: it builds High with it on.)
#include "BvhTestMeshes.h"
#include "bvh/BvhBuilder.h"
#include "bvh/BvhReinsertionOptimizer.h"
#include "bvh/BvhStatistics.h"

#include <QElapsedTimer>
#include <QTest>

#include <algorithm>
#include <cstring>
#include <vector>

using namespace lucent;

namespace {
/// Each leaf's sorted references, the leaves sorted: what must not change.
std::vector<std::vector<std::uint32_t>> leafContents(const Bvh& bvh)
{
    std::vector<std::vector<std::uint32_t>> out;
    std::vector<std::uint32_t> stack{0};
    while (!stack.empty()) {
        const auto& n = bvh.nodes[stack.back()];
        stack.pop_back();
        if (n.triangleCount > 0) {
            std::vector<std::uint32_t> refs(bvh.triangleRefs.begin() + n.firstChildOrTriangle,
                                            bvh.triangleRefs.begin() + n.firstChildOrTriangle + n.triangleCount);
            std::sort(refs.begin(), refs.end());
            out.push_back(std::move(refs));
        } else {
            stack.push_back(n.firstChildOrTriangle);
            stack.push_back(n.firstChildOrTriangle + 1);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// Every interior box is exactly the union of its children's.
bool boxesAreTight(const Bvh& bvh)
{
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const auto& n = bvh.nodes[i];
        if (i == 1 || n.triangleCount > 0)
            continue;
        const auto& a = bvh.nodes[n.firstChildOrTriangle];
        const auto& b = bvh.nodes[n.firstChildOrTriangle + 1];
        if (glm::min(a.min, b.min) != n.min || glm::max(a.max, b.max) != n.max)
            return false;
    }
    return true;
}

BvhBuildOptions highWithout()
{
    BvhBuildOptions o;
    o.quality = BvhQuality::High;
    o.reinsertion = false;
    return o;
}
} // namespace

class BvhReinsertionTest : public QObject
{
    Q_OBJECT
private slots:
    void lowersTheSahOfRealScenes_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("sponza") << "sponza-dabrovic/sponza.gltf";
        QTest::newRow("flight-helmet") << "flight-helmet/FlightHelmet.gltf";
        QTest::newRow("littlest-tokyo") << "littlest-tokyo/LittlestTokyo.glb";
    }

    void lowersTheSahOfRealScenes()
    {
        QFETCH(QString, file);
        const auto triangles = bvhtest::loadSceneTriangles(std::string(LUCENT_SCENES_DIR "/") + file.toStdString());
        QVERIFY(!triangles.empty());
        const Bvh plain = buildBvh(triangles, highWithout());
        BvhReinsertionReport report;
        QElapsedTimer timer;
        timer.start();
        const Bvh optimised = optimizeByReinsertion(plain, {}, &report);
        const qint64 ms = timer.elapsed();
        const auto before = BvhStatistics::compute(plain, triangles, 1.0f, 1.0f);
        const auto after = BvhStatistics::compute(optimised, triangles, 1.0f, 1.0f);
        qInfo("%s: SAH %.3f -> %.3f (interior %.3f -> %.3f), EPO %.3f -> %.3f, %d passes, %zu moves, depth %u -> %u, %lld ms",
              qPrintable(file), before.sah, after.sah, before.sahInterior, after.sahInterior, before.epo, after.epo,
              report.passes, report.moves, before.maxDepth, after.maxDepth, ms);
        QVERIFY(report.moves > 0);
        QVERIFY2(after.sah < before.sah, "no lower SAH");
        QCOMPARE(after.sahLeaves, before.sahLeaves); // leaves untouched
        QVERIFY(std::abs(after.sahInterior - report.interiorAreaAfter) < 1e-6 * after.sahInterior);
        QCOMPARE(leafContents(optimised), leafContents(plain));
        QCOMPARE(after.nodes, before.nodes);
        QVERIFY(boxesAreTight(optimised));
        QVERIFY(after.maxDepth < Bvh::maxDepth);
        // The build's own path gives the same tree, deterministically.
        const Bvh viaBuild = buildBvh(triangles);
        QCOMPARE(viaBuild.nodes.size(), optimised.nodes.size());
        QVERIFY(std::memcmp(viaBuild.nodes.data(), optimised.nodes.data(), optimised.nodes.size() * sizeof(optimised.nodes[0])) == 0);
        QCOMPARE(viaBuild.triangleRefs, optimised.triangleRefs);
    }

    void keepsRayAnswersOnASoup()
    {
        // Overlapping random triangles: little to gain, but nothing may get worse or wrong.
        const auto soup = bvhtest::triangleSoup(20000, glm::vec3(0.0f), 100.0f, 7);
        BvhBuildOptions fast;
        fast.quality = BvhQuality::Fast;
        const Bvh plain = buildBvh(soup, fast);
        BvhReinsertionReport report;
        const Bvh optimised = optimizeByReinsertion(plain, {}, &report);
        const auto before = BvhStatistics::compute(plain, soup, 1.0f, 1.0f);
        const auto after = BvhStatistics::compute(optimised, soup, 1.0f, 1.0f);
        qInfo("soup: SAH %.3f -> %.3f", before.sah, after.sah);
        QVERIFY(after.sah <= before.sah);
        QCOMPARE(leafContents(optimised), leafContents(plain));
        QVERIFY(boxesAreTight(optimised));
        // Rays still find what brute force finds.
        const auto rays = bvhtest::randomRays(soup, 4000, 11);
        const auto expected = bvhtest::bruteForceHits(soup, rays);
        for (std::size_t i = 0; i < rays.size(); ++i) {
            BvhHit hit;
            intersectClosest(optimised, soup, rays[i], hit);
            QCOMPARE(hit.hit(), expected[i].hit());
            if (hit.hit())
                QVERIFY(std::abs(hit.t - expected[i].t) <= 1e-6f * std::max(1.0f, expected[i].t));
        }
    }

    void smallTreesAreLeftAlone()
    {
        const std::vector<BvhTriangle> one{{glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}};
        const Bvh single = buildBvh(one, highWithout());
        BvhReinsertionReport report;
        const Bvh same = optimizeByReinsertion(single, {}, &report);
        QCOMPARE(same.nodes.size(), single.nodes.size());
        QCOMPARE(report.moves, std::size_t(0));
    }
};

QTEST_GUILESS_MAIN(BvhReinsertionTest)
#include "BvhReinsertionTest.moc"
