// Per-pass timings (gl::GpuTimer through Renderer::passTimings) on headless EGL: a frame names
// the passes it ran and no others, times are finite and never negative, more pixels take longer
// (a loose ratio between the fastest of several frames: no absolute time, the machine is shared),
// the editor's reads lag the frame being drawn and never wait, and without timer queries the CPU
// clock stands in and says so.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace lucent;

class PassTimingsTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    std::unique_ptr<gl::Framebuffer> m_target;

    /// A floor, a wall and a sphere under a sun that casts shadows.
    static RenderScene scene()
    {
        RenderScene s;
        s.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 2.0f, 0);
        shapes::addSquare(s, {0.0f, 1.0f, -2.0f}, {0, 0, 1}, 2.0f, 0);
        shapes::addSphere(s, {0.0f, 0.5f, 0.0f}, 0.5f, 0, 16, 32);
        s.lights.push_back(shapes::directionalLight(glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f)), glm::vec3(3.0f)));
        return s;
    }

    /// One frame as the editor draws it (render, then present into a framebuffer of that size).
    void drawFrame(int size)
    {
        if (!m_target || m_target->width() != size)
            (m_target = std::make_unique<gl::Framebuffer>())->create(size, size, {GL_RGBA8}, 0);
        m_renderer->render(shapes::lookAt({0.0f, 1.5f, 3.0f}, {0.0f, 0.5f, 0.0f}, {0, 1, 0}), size, size);
        m_renderer->present(m_target->id(), size, size);
    }

    /// drawFrame(), waited for: passTimings() is then that frame's.
    const FrameTimings& timedFrame(int size)
    {
        drawFrame(size);
        m_renderer->passTimer().finishFrame();
        return m_renderer->passTimings();
    }

    static const PassTiming* find(const FrameTimings& t, const char* name)
    {
        for (const PassTiming& p : t.passes)
            if (p.name == name)
                return &p;
        return nullptr;
    }

    static QStringList names(const FrameTimings& t)
    {
        QStringList n;
        for (const PassTiming& p : t.passes)
            n << QString::fromStdString(p.name);
        return n;
    }

    /// The fastest of `frames` frames' time for pass `name`: noise on a shared machine only adds.
    double fastest(int size, const char* name, bool finished, int frames = 5)
    {
        m_renderer->passTimer().setFinishPasses(finished);
        double best = 1e30;
        for (int f = 0; f < frames; ++f) {
            const PassTiming* p = find(timedFrame(size), name);
            if (!p)
                return -1.0;
            best = std::min(best, finished ? p->cpuMs : p->gpuMs);
        }
        m_renderer->passTimer().setFinishPasses(false);
        return best;
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->updateScene(scene(), RenderChangeAll);
        qInfo("GL_TIME_ELAPSED queries: %s", m_renderer->passTimer().hasQueries() ? "yes" : "no");
    }

    void cleanupTestCase()
    {
        m_target.reset();
        m_renderer.reset();
        m_context.reset();
    }

    void aFrameNamesThePassesItRan()
    {
        m_renderer->settings() = RenderSettings{};
        m_renderer->editScene([](RenderScene&) {}, RenderChangeLights); // the shadow maps are drawn again
        const FrameTimings first = timedFrame(64);
        QCOMPARE(names(first), QStringList({"shadows", "cull", "gbuffer", "lighting", "forward", "tonemap", "overlay"}));
        QCOMPARE(first.gpuQueries, m_renderer->passTimer().hasQueries());
        // The maps are cached: the next frame does not draw them. Turned off, culling is no pass.
        m_renderer->settings().frustumCulling = false;
        QCOMPARE(names(timedFrame(64)), QStringList({"gbuffer", "lighting", "forward", "tonemap", "overlay"}));
        QVERIFY(timedFrame(64).frame > first.frame);
        m_renderer->settings().frustumCulling = true;

        m_renderer->settings().bloom = true;
        QVERIFY(names(timedFrame(64)).contains("bloom"));
        m_renderer->settings().bloom = false;
        QVERIFY(!names(timedFrame(64)).contains("bloom"));

        // VXGI voxelizes once, then traces cones every frame.
        m_renderer->settings().vxgi = true;
        m_renderer->settings().voxels.resolution = 32;
        const QStringList vxgi = names(timedFrame(64));
        QVERIFY2(vxgi.contains("voxelize") && vxgi.contains("conetrace"), qPrintable(vxgi.join(' ')));
        const QStringList still = names(timedFrame(64));
        QVERIFY2(!still.contains("voxelize") && still.contains("conetrace"), qPrintable(still.join(' ')));
        m_renderer->settings() = RenderSettings{};
    }

    void timesAreFiniteAndAddUp()
    {
        m_renderer->settings() = RenderSettings{};
        for (bool finished : {false, true}) {
            m_renderer->passTimer().setFinishPasses(finished);
            const FrameTimings& t = timedFrame(96);
            QCOMPARE(t.finishedPasses, finished);
            double gpu = 0.0, cpu = 0.0;
            for (const PassTiming& p : t.passes) {
                QVERIFY2(std::isfinite(p.gpuMs) && p.gpuMs >= 0.0, p.name.c_str());
                QVERIFY2(std::isfinite(p.cpuMs) && p.cpuMs >= 0.0, p.name.c_str());
                gpu += p.gpuMs;
                cpu += p.cpuMs;
            }
            QCOMPARE(t.gpuMs, gpu);
            // The passes' CPU intervals lie apart inside the frame's, on the same clock.
            QVERIFY(cpu <= t.cpuMs + 1e-6);
        }
        m_renderer->passTimer().setFinishPasses(false);
    }

    void morePixelsTakeLonger()
    {
        // 64 times the pixels. The lighting pass is a compute dispatch, which timer queries time
        // in full on llvmpipe too; a draw can be rasterized after its query ends there, so the
        // G-buffer's cost is read with each pass run to its end. The bound is loose on purpose.
        m_renderer->settings() = RenderSettings{};
        timedFrame(32);
        timedFrame(256); // targets made and programs warm at both sizes
        const double lightSmall = fastest(32, "lighting", false), lightLarge = fastest(256, "lighting", false);
        const double gbufSmall = fastest(32, "gbuffer", true), gbufLarge = fastest(256, "gbuffer", true);
        qInfo("lighting (query) %.3f -> %.3f ms, G-buffer (finished) %.3f -> %.3f ms", lightSmall, lightLarge,
              gbufSmall, gbufLarge);
        QVERIFY(lightSmall >= 0.0 && gbufSmall >= 0.0);
        QVERIFY2(lightLarge > 2.0 * lightSmall, "lighting: 256x256 not above twice 32x32");
        QVERIFY2(gbufLarge > 2.0 * gbufSmall, "G-buffer: 256x256 not above twice 32x32");
    }

    void editorReadsLagAndNeverWait()
    {
        // Without finishFrame() the timings reported are of an earlier frame than the one being
        // drawn (render() begins a frame; its own queries are not read until a later one).
        m_renderer->settings() = RenderSettings{};
        const std::uint64_t before = timedFrame(64).frame;
        for (int f = 1; f <= 6; ++f) {
            drawFrame(64);
            QVERIFY(m_renderer->passTimings().frame < before + std::uint64_t(f));
        }
        m_renderer->passTimer().finishFrame();
        QCOMPARE(m_renderer->passTimings().frame, before + 6);
    }

    void withoutQueriesTheCpuClockStandsIn()
    {
        gl::GpuTimer timer(false);
        QVERIFY(!timer.hasQueries());
        QCOMPARE(timer.results().frame, std::uint64_t(0));
        gl::Framebuffer fb;
        fb.create(128, 128, {GL_RGBA8}, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, fb.id());
        timer.setFinishPasses(true);
        timer.beginFrame();
        {
            gl::GpuTimer::Scope outer(timer, "clear");
            glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            gl::GpuTimer::Scope inner(timer, "nested"); // counted in the outer pass
            QTest::qSleep(5);
        }
        timer.finishFrame();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        const FrameTimings& t = timer.results();
        QCOMPARE(t.frame, std::uint64_t(1));
        QVERIFY(!t.gpuQueries && t.finishedPasses);
        QCOMPARE(names(t), QStringList({"clear"}));
        QCOMPARE(t.passes[0].gpuMs, t.passes[0].cpuMs);
        QVERIFY2(t.passes[0].cpuMs >= 4.0, "the pass's clock missed the sleep inside it");
        QVERIFY(t.cpuMs >= t.passes[0].cpuMs);
    }
};

QTEST_GUILESS_MAIN(PassTimingsTest)
#include "PassTimingsTest.moc"
