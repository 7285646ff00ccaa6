// The BVH builders and CPU traversal: for every quality level and layout (binary, and the wide one
// collapsed from it) the closest hit equals a brute-force loop over all triangles on random rays,
// any-hit agrees with it, the tree is well formed and
// references every valid triangle, builds are byte-for-byte deterministic, and rays aimed at the
// shared edges and vertices of a closed mesh never slip through. Real scenes (shared scenes,
// Debian's assimp test models) and generated pathological meshes.
#include "BvhTestMeshes.h"
#include "bvh/BvhBuilder.h"
#include "bvh/BvhTraversal.h"
#include "bvh/RayTriangle.h"
#include "bvh/WideBvh.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

using namespace lucent;
using namespace lucent::bvhtest;

namespace {

constexpr BvhQuality kQualities[] = {BvhQuality::Fast, BvhQuality::Medium, BvhQuality::High};

const char* name(BvhQuality q)
{
    return q == BvhQuality::Fast ? "fast" : (q == BvhQuality::Medium ? "medium" : "high");
}

bool finite(const BvhTriangle& t)
{
    for (glm::vec3 p : {t.v0, t.v1, t.v2})
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return false;
    return true;
}

bool inside(glm::vec3 p, const shared::GpuBvhNode& n)
{
    return glm::all(glm::greaterThanEqual(p, n.min)) && glm::all(glm::lessThanEqual(p, n.max));
}

/// Empty when the tree is well formed; otherwise what is wrong.
QString checkStructure(const Bvh& bvh, std::span<const BvhTriangle> tris, bool splitsAllowed)
{
    if (bvh.nodes.size() < 2 || bvh.nodes.size() % 2 != 0)
        return QStringLiteral("node count %1").arg(bvh.nodes.size());
    if (reinterpret_cast<std::uintptr_t>(bvh.nodes.data()) % 64 != 0)
        return QStringLiteral("nodes not 64-byte aligned");
    std::set<std::uint32_t> referenced;
    std::size_t visited = 0, refsInLeaves = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0u, 0u}};
    while (!stack.empty()) {
        auto [i, depth] = stack.back();
        stack.pop_back();
        ++visited;
        if (depth >= Bvh::maxDepth)
            return QStringLiteral("depth %1").arg(depth);
        const shared::GpuBvhNode& n = bvh.nodes[i];
        if (n.triangleCount > 0) {
            if (std::size_t(n.firstChildOrTriangle) + n.triangleCount > bvh.triangleRefs.size())
                return QStringLiteral("leaf %1 range out of bounds").arg(i);
            std::set<std::uint32_t> inLeaf;
            for (std::uint32_t k = 0; k < n.triangleCount; ++k) {
                std::uint32_t t = bvh.triangleRefs[n.firstChildOrTriangle + k];
                if (t >= tris.size() || !finite(tris[t]))
                    return QStringLiteral("leaf %1 references triangle %2").arg(i).arg(t);
                if (!inLeaf.insert(t).second)
                    return QStringLiteral("leaf %1 lists triangle %2 twice").arg(i).arg(t);
                if (!splitsAllowed && !(inside(tris[t].v0, n) && inside(tris[t].v1, n) && inside(tris[t].v2, n)))
                    return QStringLiteral("triangle %1 outside its leaf %2").arg(t).arg(i);
                referenced.insert(t);
            }
            refsInLeaves += n.triangleCount;
            continue;
        }
        std::uint32_t c = n.firstChildOrTriangle;
        if (c < 2 || c % 2 != 0 || c + 1 >= bvh.nodes.size())
            return QStringLiteral("node %1 has child index %2").arg(i).arg(c);
        for (std::uint32_t k : {c, c + 1}) {
            const shared::GpuBvhNode& child = bvh.nodes[k];
            if (!inside(child.min, n) || !inside(child.max, n))
                return QStringLiteral("child %1 outside its parent %2").arg(k).arg(i);
            stack.push_back({k, depth + 1});
        }
    }
    if (visited + 1 != bvh.nodes.size())
        return QStringLiteral("%1 nodes reachable of %2").arg(visited).arg(bvh.nodes.size() - 1);
    if (refsInLeaves != bvh.triangleRefs.size())
        return QStringLiteral("leaves cover %1 of %2 references").arg(refsInLeaves).arg(bvh.triangleRefs.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
        if (finite(tris[t]) && !referenced.count(std::uint32_t(t)))
            return QStringLiteral("triangle %1 in no leaf").arg(t);
    return {};
}

/// Non-finite triangles replaced by a point (never hit), for the brute-force reference: the
/// tree excludes them, and a watertight test on infinite coordinates means nothing.
std::vector<BvhTriangle> sanitised(std::span<const BvhTriangle> tris)
{
    std::vector<BvhTriangle> out(tris.begin(), tris.end());
    for (BvhTriangle& t : out)
        if (!finite(t))
            t = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
    return out;
}

/// How far apart two hits on the same surface may lie in t: the watertight test's t is a weighted
/// sum of vertex distances along the ray, so its rounding grows with the triangle's distance from
/// the ray origin, not with t (grazing rays that start near a surface lose most digits). Two
/// triangles of one surface can then order differently than their exact distances, and the tree,
/// which culls boxes by exact slab distances, may settle for the other one.
float tTolerance(const BvhRay& ray, float sceneSize)
{
    return 4e-6f * sceneSize / glm::length(ray.direction);
}

/// The wide layouts this CPU runs: 4 (SSE2) always, 8 where it has AVX2.
std::vector<int> wideWidths()
{
    return wideBvhNativeWidth() == 8 ? std::vector<int>{4, 8} : std::vector<int>{4};
}

/// Both layouts behind one interface: the binary tree with its triangles, or the wide one.
struct BinaryLayout
{
    const Bvh& bvh;
    std::span<const BvhTriangle> tris;
    bool closest(const BvhRay& ray, BvhHit& hit) const { return intersectClosest(bvh, tris, ray, hit); }
    bool any(const BvhRay& ray) const { return intersectAny(bvh, tris, ray); }
};

struct WideLayout
{
    const WideBvh& bvh;
    bool closest(const BvhRay& ray, BvhHit& hit) const { return intersectClosest(bvh, ray, hit); }
    bool any(const BvhRay& ray) const { return intersectAny(bvh, ray); }
};

/// Empty when the tree answers every ray as the brute-force reference did: the same hit and
/// distance, or (counted in `nearTies`) a genuine hit of another triangle within tTolerance.
template <typename Layout>
QString compareRays(const Layout& layout, std::span<const BvhTriangle> tris, std::span<const BvhRay> rays,
                    std::span<const BvhHit> expected, std::size_t& nearTies)
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const BvhTriangle& t : tris)
        if (finite(t))
            for (glm::vec3 p : {t.v0, t.v1, t.v2}) {
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
    const float sceneSize = lo.x <= hi.x ? glm::length(hi - lo) : 1.0f;
    std::size_t wrong = 0;
    nearTies = 0;
    QString first;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const BvhRay& ray = rays[i];
        const BvhHit& want = expected[i];
        const float tolerance = tTolerance(ray, sceneSize);
        BvhHit got;
        bool hit = layout.closest(ray, got);
        bool ok = hit == got.hit();
        if (ok && hit && want.hit()) {
            // The tree's hit must be one the triangle test confirms, never nearer than the
            // brute force's (that one is the minimum over all triangles).
            float t, u, v;
            WatertightRay w = makeWatertightRay(ray.origin, ray.direction);
            bool genuine = intersectWatertight(w, tris[got.triangle], ray.tMin, ray.tMax, t, u, v) && t == got.t;
            bool exact = got.t == want.t && (got.triangle == want.triangle || genuine);
            bool near = genuine && got.t >= want.t && got.t - want.t <= tolerance;
            ok = exact || near;
            nearTies += !exact && near;
        } else if (ok && hit != want.hit()) {
            // A hit at the very end of the ray's interval, where rounding decides.
            float edge = hit ? got.t : want.t;
            ok = std::abs(edge - ray.tMin) <= tolerance || std::abs(edge - ray.tMax) <= tolerance;
            nearTies += ok;
        }
        ok = ok && layout.any(ray) == hit;
        if (!ok && wrong++ == 0)
            first = QStringLiteral("ray %1: tree %2 t=%3 tri %4, brute force %5 t=%6 tri %7")
                        .arg(i)
                        .arg(hit)
                        .arg(double(got.t), 0, 'g', 9)
                        .arg(got.triangle)
                        .arg(want.hit())
                        .arg(double(want.t), 0, 'g', 9)
                        .arg(want.triangle);
    }
    return wrong ? QStringLiteral("%1 of %2 rays differ; first %3").arg(wrong).arg(rays.size()).arg(first)
                 : QString();
}

/// Every quality level on one triangle set against one brute-force reference.
void checkAllQualities(const char* label, std::span<const BvhTriangle> tris, std::size_t rayCount)
{
    std::vector<BvhRay> rays = randomRays(tris, rayCount, 1234);
    std::vector<BvhTriangle> reference = sanitised(tris);
    QElapsedTimer timer;
    timer.start();
    std::vector<BvhHit> expected = bruteForceHits(reference, rays);
    qInfo("%s: %zu triangles, %zu rays, brute force %.0f ms", label, tris.size(), rays.size(),
          double(timer.nsecsElapsed()) / 1e6);
    std::size_t hits = std::count_if(expected.begin(), expected.end(), [](const BvhHit& h) { return h.hit(); });
    for (BvhQuality q : kQualities) {
        BvhBuildReport report;
        BvhBuildOptions options;
        options.quality = q;
        Bvh bvh = buildBvh(tris, options, &report);
        timer.restart();
        std::size_t nearTies = 0;
        QString wrong = compareRays(BinaryLayout{bvh, tris}, tris, rays, expected, nearTies);
        qInfo("  %-6s build %8.1f ms, %zu references, %zu nodes, rays checked in %.0f ms (%zu hits, %zu near ties)",
              name(q), report.buildMilliseconds, report.references, bvh.nodes.size(),
              double(timer.nsecsElapsed()) / 1e6, hits, nearTies);
        // Near ties are rare (coplanar overlaps, grazing rays); many would mean a culling bug.
        QVERIFY2(nearTies * 100 <= rays.size(), qPrintable(QStringLiteral("%1 %2: %3 near ties")
                                                                .arg(label, name(q))
                                                                .arg(nearTies)));
        // The wide layouts collapsed from this tree, against the same reference.
        for (int width : wideWidths()) {
            timer.restart();
            const WideBvh wide = buildWideBvh(bvh, tris, width);
            const double collapseMs = double(timer.nsecsElapsed()) / 1e6;
            timer.restart();
            std::size_t wideNearTies = 0;
            QString wideWrong = compareRays(WideLayout{wide}, tris, rays, expected, wideNearTies);
            qInfo("  %-6s %d-wide: collapsed in %.1f ms, %zu nodes, %zu groups, rays checked in %.0f ms (%zu near ties)",
                  name(q), width, collapseMs, wide.nodeCount(), wide.groupCount(), double(timer.nsecsElapsed()) / 1e6,
                  wideNearTies);
            QVERIFY2(wideNearTies * 100 <= rays.size(), qPrintable(QStringLiteral("%1 %2 %3-wide: %4 near ties")
                                                                        .arg(label, name(q))
                                                                        .arg(width)
                                                                        .arg(wideNearTies)));
            QVERIFY2(wideWrong.isEmpty(),
                     qPrintable(QStringLiteral("%1 %2 %3-wide: %4").arg(label, name(q)).arg(width).arg(wideWrong)));
        }
        QCOMPARE(report.inputTriangles, tris.size());
        std::size_t excluded = std::count_if(tris.begin(), tris.end(), [](const BvhTriangle& t) { return !finite(t); });
        QCOMPARE(report.excludedTriangles, excluded);
        QString structure = checkStructure(bvh, tris, q == BvhQuality::High);
        QVERIFY2(structure.isEmpty(), qPrintable(QStringLiteral("%1 %2: %3").arg(label, name(q), structure)));
        QVERIFY2(wrong.isEmpty(), qPrintable(QStringLiteral("%1 %2: %3").arg(label, name(q), wrong)));
    }
}

/// Rays that the brute force costs about this many ray/triangle tests for, per scene.
constexpr double kSceneTestBudget = 1.5e9;

std::size_t raysFor(std::size_t triangles)
{
    return std::clamp<std::size_t>(std::size_t(kSceneTestBudget / double(std::max<std::size_t>(triangles, 1))),
                                   1000, 100000);
}

} // namespace

class BvhTest : public QObject
{
    Q_OBJECT
private slots:
    void emptyInput()
    {
        for (BvhQuality q : kQualities) {
            BvhBuildReport report;
            Bvh bvh = buildBvh({}, {q}, &report);
            QCOMPARE(bvh.nodes.size(), std::size_t(2));
            QVERIFY(bvh.triangleRefs.empty());
            QCOMPARE(report.references, std::size_t(0));
            BvhHit hit;
            BvhRay ray{glm::vec3(0.0f), glm::vec3(0, 0, 1)};
            QVERIFY(!intersectClosest(bvh, {}, ray, hit));
            QVERIFY(!intersectAny(bvh, {}, ray));
            BvhRay nan{glm::vec3(NAN), glm::vec3(NAN)};
            QVERIFY(!intersectClosest(bvh, {}, nan, hit));
            for (int width : wideWidths()) {
                const WideBvh wide = buildWideBvh(bvh, {}, width);
                QVERIFY(!intersectClosest(wide, ray, hit));
                QVERIFY(!intersectAny(wide, ray));
            }
        }
    }

    void singleTriangle()
    {
        std::vector<BvhTriangle> tris = {{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}};
        for (BvhQuality q : kQualities) {
            Bvh bvh = buildBvh(tris, {q});
            QCOMPARE(bvh.nodes.size(), std::size_t(2));
            QCOMPARE(bvh.nodes[0].triangleCount, 1u);
            BvhHit hit;
            QVERIFY(intersectClosest(bvh, tris, {glm::vec3(0.25f, 0.5f, 2.0f), glm::vec3(0, 0, -1)}, hit));
            QCOMPARE(hit.t, 2.0f);
            QCOMPARE(hit.triangle, 0u);
            QCOMPARE(hit.u, 0.25f);
            QCOMPARE(hit.v, 0.5f);
            QVERIFY(!intersectAny(bvh, tris, {glm::vec3(0.25f, 0.5f, 2.0f), glm::vec3(0, 0, -1), 0.0f, 1.5f}));
            QVERIFY(!intersectAny(bvh, tris, {glm::vec3(0.75f, 0.5f, 2.0f), glm::vec3(0, 0, -1)}));
            for (int width : wideWidths()) {
                const WideBvh wide = buildWideBvh(bvh, tris, width);
                BvhHit wideHit;
                QVERIFY(intersectClosest(wide, {glm::vec3(0.25f, 0.5f, 2.0f), glm::vec3(0, 0, -1)}, wideHit));
                QCOMPARE(wideHit.t, 2.0f);
                QCOMPARE(wideHit.triangle, 0u);
                QCOMPARE(wideHit.u, 0.25f);
                QCOMPARE(wideHit.v, 0.5f);
                QVERIFY(!intersectAny(wide, {glm::vec3(0.25f, 0.5f, 2.0f), glm::vec3(0, 0, -1), 0.0f, 1.5f}));
                QVERIFY(!intersectAny(wide, {glm::vec3(0.75f, 0.5f, 2.0f), glm::vec3(0, 0, -1)}));
            }
        }
        checkAllQualities("single triangle", tris, 100000);
    }

    void nonFiniteVerticesAreExcluded()
    {
        std::vector<BvhTriangle> tris = triangleSoup(2000, glm::vec3(0.0f), 10.0f, 7);
        std::size_t poisoned = 0;
        for (std::size_t i = 0; i < tris.size(); i += 7, ++poisoned)
            (i % 3 == 0 ? tris[i].v1.y : tris[i].v2.z) = i % 2 ? NAN : (i % 4 ? INFINITY : -INFINITY);
        BvhBuildReport report;
        buildBvh(tris, {}, &report);
        QCOMPARE(report.excludedTriangles, poisoned);
        QCOMPARE(report.inputTriangles, tris.size());
        checkAllQualities("non-finite", tris, 100000);

        std::vector<BvhTriangle> allBad(5, BvhTriangle{glm::vec3(NAN), glm::vec3(1.0f), glm::vec3(2.0f)});
        Bvh none = buildBvh(allBad, {}, &report);
        QCOMPARE(report.excludedTriangles, std::size_t(5));
        QVERIFY(none.triangleRefs.empty());
        BvhHit hit;
        QVERIFY(!intersectClosest(none, allBad, {glm::vec3(0.0f), glm::vec3(1.0f)}, hit));
        for (int width : wideWidths())
            QVERIFY(!intersectClosest(buildWideBvh(none, allBad, width), {glm::vec3(0.0f), glm::vec3(1.0f)}, hit));
    }

    void pathologicalMeshes_data()
    {
        QTest::addColumn<int>("mesh");
        QTest::newRow("soup") << 0;
        QTest::newRow("degenerates") << 1;
        QTest::newRow("slivers") << 2;
        QTest::newRow("coplanar") << 3;
        QTest::newRow("far from origin") << 4;
        QTest::newRow("huge") << 5;
        QTest::newRow("identical") << 6;
    }

    void pathologicalMeshes()
    {
        QFETCH(int, mesh);
        std::vector<BvhTriangle> tris;
        switch (mesh) {
        case 0: tris = triangleSoup(3000, glm::vec3(0.0f), 10.0f, 1); break;
        case 1: tris = withDegenerates(2000, 2); break;
        case 2: tris = slivers(2000, 3); break;
        case 3: {
            tris = planeGrid(30, glm::vec3(-5.0f, -5.0f, 0.0f), 10.0f); // overlapping in-plane soup too
            for (BvhTriangle t : triangleSoup(600, glm::vec3(-5.0f), 10.0f, 4)) {
                t.v0.z = t.v1.z = t.v2.z = 0.0f;
                tris.push_back(t);
            }
            break;
        }
        case 4: tris = triangleSoup(2000, glm::vec3(1e7f, -1e7f, 1e7f), 200.0f, 5); break;
        case 5: tris = triangleSoup(2000, glm::vec3(-5e14f), 1e15f, 6); break;
        default:
            tris.assign(600, BvhTriangle{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 1)});
            break;
        }
        checkAllQualities(QTest::currentDataTag(), tris, 100000);
    }

    void sharedEdgesAndVerticesDoNotLeak()
    {
        for (glm::vec3 centre : {glm::vec3(0.3f, -0.2f, 0.1f), glm::vec3(1e4f, -3e4f, 2e4f)}) {
            std::vector<BvhTriangle> sphere = closedSphere(4, centre, 2.0f);
            std::vector<glm::vec3> targets;
            for (const BvhTriangle& t : sphere)
                targets.insert(targets.end(), {t.v0, (t.v0 + t.v1) * 0.5f, t.v1 * 0.5f + t.v2 * 0.5f});
            for (BvhQuality q : kQualities) {
                Bvh bvh = buildBvh(sphere, {q});
                const WideBvh wide4 = buildWideBvh(bvh, sphere, 4), wideNative = buildWideBvh(bvh, sphere);
                std::size_t leaks = 0;
                for (const glm::vec3& target : targets) {
                    // From inside every ray must hit; from outside, aimed through the surface.
                    glm::vec3 inner = centre + glm::vec3(0.01f, -0.02f, 0.015f);
                    BvhRay out{inner, target - inner};
                    BvhRay in{centre + (target - centre) * 3.0f, target - (centre + (target - centre) * 3.0f)};
                    for (const BvhRay& ray : {out, in}) {
                        BvhHit hit;
                        if (!intersectClosest(bvh, sphere, ray, hit) || !intersectAny(bvh, sphere, ray))
                            ++leaks;
                        for (const WideBvh* wide : {&wide4, &wideNative}) {
                            BvhHit wideHit;
                            if (!intersectClosest(*wide, ray, wideHit) || !intersectAny(*wide, ray))
                                ++leaks;
                        }
                    }
                }
                QVERIFY2(leaks == 0, qPrintable(QStringLiteral("%1 of %2 tests leaked (%3)")
                                                    .arg(leaks)
                                                    .arg(6 * targets.size())
                                                    .arg(name(q))));
            }
        }
    }

    void buildsAreDeterministic()
    {
        std::vector<BvhTriangle> tris = triangleSoup(60000, glm::vec3(0.0f), 100.0f, 9);
        for (BvhQuality q : kQualities) {
            BvhBuildOptions two{q, 2}, one{q, 1};
            Bvh a = buildBvh(tris, two), b = buildBvh(tris, two), c = buildBvh(tris, one);
            for (const Bvh* other : {&b, &c}) {
                QCOMPARE(other->nodes.size(), a.nodes.size());
                QVERIFY(std::memcmp(other->nodes.data(), a.nodes.data(), a.nodes.size() * sizeof(a.nodes[0])) == 0);
                QVERIFY(other->triangleRefs == a.triangleRefs);
            }
        }
    }

    void preSplittingStaysWithinBudget()
    {
        // Long diagonal triangles fill their boxes worst: the budget is spent, and not exceeded.
        std::vector<BvhTriangle> tris = slivers(5000, 11);
        BvhBuildReport report;
        BvhBuildOptions options;
        options.splitBudget = 0.3f;
        buildBvh(tris, options, &report);
        QVERIFY(report.references > tris.size() + tris.size() / 5);
        QVERIFY(report.references <= tris.size() + std::size_t(0.3 * tris.size()));
        options.allowSplits = false;
        buildBvh(tris, options, &report);
        QCOMPARE(report.references, tris.size());
    }

    void scenes_data()
    {
        QTest::addColumn<QString>("path");
        QTest::newRow("sponza") << QStringLiteral(LUCENT_SCENES_DIR "/sponza-dabrovic/sponza.gltf");
        QTest::newRow("flight-helmet") << QStringLiteral(LUCENT_SCENES_DIR "/flight-helmet/FlightHelmet.gltf");
        QTest::newRow("littlest-tokyo") << QStringLiteral(LUCENT_SCENES_DIR "/littlest-tokyo/LittlestTokyo.glb");
        QTest::newRow("2CylinderEngine") << QStringLiteral(
            "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    }

    void scenes()
    {
        QFETCH(QString, path);
        if (!QFileInfo::exists(path))
            QSKIP(qPrintable(path + QStringLiteral(" not present")));
        std::vector<BvhTriangle> tris = loadSceneTriangles(path.toStdString());
        QVERIFY(!tris.empty());
        checkAllQualities(QTest::currentDataTag(), tris, raysFor(tris.size()));
    }
};

QTEST_GUILESS_MAIN(BvhTest)
#include "BvhTest.moc"
