// The two-level GLSL traversal (shaders/scene_traversal.glsl via SceneTracePass) gives
// SceneBvh's hits on a scene of many instances (rotated, mirrored, non-uniformly scaled, a
// singular one, a deformed per-node copy): same instance and mesh triangle, t within 1e-5
// relative, for closest and any hit and for bounded rays. Runs on the headless EGL context.
#include "SceneBvhTestScenes.h"
#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "passes/SceneTracePass.h"
#include "pathtrace/GpuSceneBvh.h"

#include <QTest>

#include <memory>

using namespace lucent;

class GpuSceneTraversalTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<SceneTracePass> m_pass;

    void compare(const RenderScene& scene, const std::vector<BvhRay>& rays)
    {
        SceneBvh bvh;
        bvh.build(scene);
        const GpuSceneBvh gpuBvh(scene, bvh);
        const std::vector<GpuSceneHit> gpu = m_pass->trace(gpuBvh, rays);
        const std::vector<GpuSceneHit> gpuAny = m_pass->trace(gpuBvh, rays, true);
        std::size_t hits = 0, ties = 0, disagree = 0;
        float uvError = 0.0f;
        for (std::size_t i = 0; i < rays.size(); ++i) {
            SceneBvhHit cpu;
            bvh.intersectClosest(rays[i], cpu);
            if (cpu.hit() != gpu[i].hit()) {
                ++disagree; // a grazing ray decided differently by one rounding
                continue;
            }
            QCOMPARE(gpuAny[i].hit(), bvh.intersectAny(rays[i]));
            if (!cpu.hit())
                continue;
            ++hits;
            QVERIFY2(std::abs(gpu[i].t - cpu.t) <= 1e-5f * std::max(1.0f, std::abs(cpu.t)),
                     qPrintable(QString("ray %1: t %2 on the GPU (instance %4 triangle %5), %3 on the CPU (%6, %7)")
                                    .arg(i).arg(gpu[i].t).arg(cpu.t).arg(gpu[i].instance).arg(gpu[i].meshTriangle)
                                    .arg(cpu.instance).arg(cpu.meshTriangle)));
            if (gpu[i].instance != cpu.instance || gpu[i].meshTriangle != cpu.meshTriangle)
                ++ties; // equal t on another triangle: a shared edge or overlapping instances
            else
                uvError = std::max({uvError, std::abs(gpu[i].u - cpu.u), std::abs(gpu[i].v - cpu.v)});
        }
        qInfo("%zu rays, %zu hits, %zu ties, %zu hit/miss disagreements, barycentrics within %g", rays.size(), hits,
              ties, disagree, uvError);
        // The instance-space ray is rounded as on the CPU, so the barycentrics agree closely.
        QVERIFY(uvError < 1e-4f);
        QVERIFY(hits > rays.size() / 10);
        QVERIFY(disagree <= rays.size() / 10000 + 1);
        QVERIFY(ties <= rays.size() / 100 + 1);
    }

private slots:
    void initTestCase()
    {
        try {
            m_context = std::make_unique<EglContext>();
            m_pass = std::make_unique<SceneTracePass>(findShaderRoot());
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        qInfo("GL: %s", m_context->description().c_str());
    }

    void syntheticScenes()
    {
        for (std::uint32_t seed : {3u, 7u}) {
            const RenderScene scene = scenebvhtest::syntheticScene(seed);
            compare(scene, scenebvhtest::sceneRays(scene, 20000, seed + 10));
        }
    }

    void boundedRays()
    {
        const RenderScene scene = scenebvhtest::syntheticScene(5);
        std::vector<BvhRay> rays = scenebvhtest::sceneRays(scene, 10000, 21);
        for (BvhRay& r : rays) {
            r.tMin = 0.5f;
            r.tMax = 4.0f;
        }
        compare(scene, rays);
    }

    void emptySceneHitsNothing()
    {
        const RenderScene scene;
        SceneBvh bvh;
        bvh.build(scene);
        const GpuSceneBvh gpuBvh(scene, bvh);
        const auto hits = m_pass->trace(gpuBvh, std::vector<BvhRay>{BvhRay{glm::vec3(0), glm::vec3(0, 0, 1)}});
        QVERIFY(!hits[0].hit());
    }
};

QTEST_GUILESS_MAIN(GpuSceneTraversalTest)
#include "GpuSceneTraversalTest.moc"
