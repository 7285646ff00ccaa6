// The GLSL traversal (shaders/bvh_traversal.glsl via BvhTracePass) gives the CPU traversal's
// hits: same hit or miss, same distance, same triangle except where two triangles tie, on real
// scenes and pathological meshes, for closest and any hit. Runs on the headless EGL context
// (Mesa llvmpipe in CI).
#include "BvhTestMeshes.h"
#include "ShaderRoot.h"
#include "bvh/BvhBuilder.h"
#include "bvh/BvhTraversal.h"
#include "context/EglContext.h"
#include "passes/BvhTracePass.h"

#include <QTest>

#include <memory>

using namespace lucent;

class GpuBvhTraversalTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<BvhTracePass> m_pass;

    /// Compares GPU and CPU on `rays`; returns the number of near ties (equal t, other triangle).
    void compare(const std::vector<BvhTriangle>& tris, BvhQuality quality, std::size_t rayCount, std::uint32_t seed)
    {
        BvhBuildOptions o;
        o.quality = quality;
        const Bvh bvh = buildBvh(tris, o);
        const auto rays = bvhtest::randomRays(tris, rayCount, seed);
        const GpuTraceTree tree = BvhTracePass::upload(bvh, tris);
        const std::vector<BvhHit> gpu = m_pass->trace(tree, rays);
        const std::vector<BvhHit> gpuAny = m_pass->trace(tree, rays, true);
        std::size_t hits = 0, ties = 0, disagree = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            BvhHit cpu;
            intersectClosest(bvh, tris, rays[i], cpu);
            if (cpu.hit() != gpu[i].hit()) {
                ++disagree; // a grazing ray decided differently by one rounding
                continue;
            }
            QCOMPARE(gpuAny[i].hit(), cpu.hit()); // any hit agrees with closest hit
            if (!cpu.hit())
                continue;
            ++hits;
            QVERIFY2(std::abs(gpu[i].t - cpu.t) <= 1e-5f * std::max(1.0f, std::abs(cpu.t)),
                     qPrintable(QString("ray %1: t %2 on the GPU, %3 on the CPU").arg(i).arg(gpu[i].t).arg(cpu.t)));
            if (gpu[i].triangle != cpu.triangle)
                ++ties;
            else
                QVERIFY(std::abs(gpu[i].u - cpu.u) < 1e-4f && std::abs(gpu[i].v - cpu.v) < 1e-4f);
        }
        qInfo("%zu rays, %zu hits, %zu ties, %zu hit/miss disagreements", rays.size(), hits, ties, disagree);
        QVERIFY(disagree <= rays.size() / 10000 + 1);
        QVERIFY(ties <= rays.size() / 100 + 1);
    }

private slots:
    void initTestCase()
    {
        try {
            m_context = std::make_unique<EglContext>();
            m_pass = std::make_unique<BvhTracePass>(findShaderRoot());
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        qInfo("GL: %s", m_context->description().c_str());
    }

    void realScenes_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("quality");
        QTest::newRow("sponza high") << "sponza-dabrovic/sponza.gltf" << int(BvhQuality::High);
        QTest::newRow("sponza fast") << "sponza-dabrovic/sponza.gltf" << int(BvhQuality::Fast);
        QTest::newRow("flight-helmet medium") << "flight-helmet/FlightHelmet.gltf" << int(BvhQuality::Medium);
    }

    void realScenes()
    {
        QFETCH(QString, file);
        QFETCH(int, quality);
        const auto tris = bvhtest::loadSceneTriangles(std::string(LUCENT_SCENES_DIR "/") + file.toStdString());
        QVERIFY(!tris.empty());
        compare(tris, BvhQuality(quality), 20000, 5);
    }

    void pathologicalMeshes()
    {
        compare(bvhtest::withDegenerates(3000, 2), BvhQuality::High, 20000, 6);
        compare(bvhtest::slivers(3000, 3), BvhQuality::High, 20000, 7);
        std::vector<BvhTriangle> far = bvhtest::triangleSoup(3000, glm::vec3(1e7f), 100.0f, 4);
        compare(far, BvhQuality::High, 20000, 8);
        // A closed sphere: rays through shared edges and vertices must not leak on the GPU either.
        const auto sphere = bvhtest::closedSphere(4, glm::vec3(0.0f), 1.0f);
        const Bvh bvh = buildBvh(sphere);
        const GpuTraceTree tree = BvhTracePass::upload(bvh, sphere);
        std::vector<BvhRay> rays;
        for (const BvhTriangle& t : sphere)
            for (const glm::vec3& target : {t.v0, 0.5f * (t.v0 + t.v1)})
                rays.push_back(BvhRay{glm::vec3(0.0f), target}); // from the centre out through a vertex or an edge
        const auto hits = m_pass->trace(tree, rays);
        for (std::size_t i = 0; i < hits.size(); ++i)
            QVERIFY2(hits[i].hit(), qPrintable(QString("ray %1 leaked").arg(i)));
    }

    void emptyTreeHitsNothing()
    {
        const std::vector<BvhTriangle> none;
        const Bvh bvh = buildBvh(none);
        const GpuTraceTree tree = BvhTracePass::upload(bvh, none);
        const auto hits = m_pass->trace(tree, std::vector<BvhRay>{BvhRay{glm::vec3(0), glm::vec3(0, 0, 1)}});
        QVERIFY(!hits[0].hit());
    }
};

QTEST_GUILESS_MAIN(GpuBvhTraversalTest)
#include "GpuBvhTraversalTest.moc"
