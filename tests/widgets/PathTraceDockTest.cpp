// The path-trace dock: traces the viewport's view to a target sample count and stops, starts
// over when the scene or the camera changes, pauses, shows the AOVs, denoises, saves EXR and PNG;
// the GPU backend (headless EGL; llvmpipe in CI) accumulates an image close to the CPU's, a
// backend switch starts over and is remembered, GPU ray sorting restarts to the same image, and
// the traversal heat view shows the BVH cost.
#include "PathTraceDock.h"
#include "PathTraceImageView.h"
#include "Viewport.h"
#include "commands/SetTransformCommand.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "ImageFile.h"
#include "pathtrace/DisplayTransform.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QFileInfo>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace lucent;

class PathTraceDockTest : public QObject
{
    Q_OBJECT
    Document m_doc;
    std::unique_ptr<Viewport> m_viewport;
    std::unique_ptr<PathTraceDock> m_dock;

    /// Waits until a frame of a new generation with at least `samples` arrives.
    bool waitForSamples(int samples, int timeoutMs = 90000)
    {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < timeoutMs) {
            if (m_dock->shownSamples() >= samples)
                return true;
            QTest::qWait(20);
        }
        return false;
    }

private slots:
    /// Mean radiance over each of n x n regions (all channels).
    static std::vector<double> regionMeans(const PathTraceFrame& f, int n)
    {
        std::vector<double> sums(std::size_t(n) * n, 0.0);
        std::vector<int> counts(sums.size(), 0);
        for (int y = 0; y < f.height; ++y)
            for (int x = 0; x < f.width; ++x) {
                const std::size_t r = std::size_t(y * n / f.height) * n + std::size_t(x * n / f.width);
                const std::size_t i = (std::size_t(y) * f.width + x) * 3;
                sums[r] += double(f.radiance[i]) + f.radiance[i + 1] + f.radiance[i + 2];
                counts[r] += 3;
            }
        for (std::size_t r = 0; r < sums.size(); ++r)
            sums[r] /= std::max(counts[r], 1);
        return sums;
    }

    /// Traces to the target from a restart on `backend` and returns the last frame.
    PathTraceFrame traceOn(PathTraceBackend backend)
    {
        const std::uint64_t before = m_dock->session().latestFrame().generation;
        const bool same = m_dock->tracedBackend() == backend;
        m_dock->setBackend(backend);
        if (same)
            m_dock->restart(); // no switch, so no restart by itself
        return finishedAfter(before);
    }

    /// The last frame of the first trace after generation `before` once it reached its target.
    PathTraceFrame finishedAfter(std::uint64_t before)
    {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < 90000) {
            const PathTraceFrame f = m_dock->session().latestFrame();
            if (f.generation > before && f.samples > 0 && !m_dock->session().running() &&
                m_dock->shownSamples() == f.samples)
                return f;
            QTest::qWait(20);
        }
        return {};
    }

    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QSettings().remove(QStringLiteral("pathTrace/backend"));
        QSettings().remove(QStringLiteral("pathTrace/sortRays"));
        m_doc.reset(makeDefaultScene(), QString());
        m_viewport = std::make_unique<Viewport>(&m_doc); // never shown: it builds its scene on the CPU
        m_viewport->resize(320, 240);
        m_dock = std::make_unique<PathTraceDock>(m_viewport.get(), &m_doc);
        m_dock->setMaxWidth(48);
        m_dock->setTargetSamples(3);
        m_dock->resize(320, 280);
        m_dock->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_dock.get()));
    }

    void tracesToTheTargetAndStops()
    {
        QSignalSpy finished(&m_dock->session(), &PathTraceSession::finished);
        QVERIFY(finished.wait(90000));
        QCOMPARE(m_dock->shownSamples(), 3);
        const QImage img = m_dock->displayedImage();
        QVERIFY(!img.isNull() && img.width() == 48);
        // Lit: not one flat colour.
        QSet<QRgb> colours;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x)
                colours.insert(img.pixel(x, y));
        QVERIFY(colours.size() > 20);
        QVERIFY(m_dock->statusText().contains("3 spp"));
        QTest::qWait(300);
        QCOMPARE(m_dock->shownSamples(), 3); // stopped
    }

    void sceneEditRestartsFromZero()
    {
        const PathTraceFrame before = m_dock->session().latestFrame();
        const NodeId box = [&] {
            for (const auto& [id, n] : m_doc.scene().nodes)
                if (n.name == "Blue box")
                    return id;
            return NodeId(kNoNode);
        }();
        Transform t = m_doc.scene().nodes.at(box).transform;
        t.translation.y += 0.5f;
        m_doc.undoStack()->push(new SetTransformCommand(&m_doc, box, t));
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->session().latestFrame().generation > before.generation, 90000);
        QVERIFY(waitForSamples(3));
        QVERIFY(m_dock->session().latestFrame().generation > before.generation);
    }

    void cameraMoveRestarts()
    {
        const std::uint64_t before = m_dock->session().latestFrame().generation;
        CameraController& cam = m_viewport->cameraController();
        RenderCamera moved = cam.camera();
        moved.view = glm::translate(moved.view, glm::vec3(0.3f, 0.0f, 0.0f));
        cam.setCamera(moved, 5.0f);
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->session().latestFrame().generation > before, 90000);
        QVERIFY(waitForSamples(3));
    }

    void pauseStopsFramesAndResumeContinues()
    {
        m_dock->setTargetSamples(0); // no limit
        m_dock->setRunning(true);
        const std::uint64_t before = m_dock->session().latestFrame().generation;
        m_dock->restart();
        // A frame of the new trace, not the last one of the previous test (on a loaded machine
        // the first pass can take longer than the checks below wait).
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->shownGeneration() > before && m_dock->shownSamples() >= 1, 90000);
        m_dock->setRunning(false);
        // Whatever fails below, the dock traces again for the tests after this one.
        auto resume = qScopeGuard([this] { m_dock->setRunning(true); });
        QTest::qWait(400); // a pass in flight may still land
        const int paused = m_dock->shownSamples();
        QTest::qWait(600);
        QCOMPARE(m_dock->shownSamples(), paused);
        QVERIFY2(m_dock->statusText().contains("paused"), qPrintable(m_dock->statusText()));
        resume.dismiss();
        m_dock->setRunning(true);
        QVERIFY(waitForSamples(paused + 1));
        m_dock->setTargetSamples(m_dock->shownSamples() + 1);
    }

    /// A target lowered to what the film already has ends the trace at once, even while
    /// paused: finished() comes and the session is idle (it once slept on as busy).
    void aLoweredTargetEndsTheTrace()
    {
        m_dock->setTargetSamples(0);
        m_dock->setRunning(true);
        QVERIFY(waitForSamples(m_dock->shownSamples() + 1)); // a pass under no limit
        m_dock->setRunning(false);
        QTest::qWait(400); // the pass in flight lands; the worker then sleeps, paused
        const int paused = m_dock->session().latestFrame().samples;
        QSignalSpy finished(&m_dock->session(), &PathTraceSession::finished);
        m_dock->setTargetSamples(1);
        m_dock->setRunning(true);
        QVERIFY(finished.wait(30000));
        QTRY_VERIFY_WITH_TIMEOUT(!m_dock->session().running(), 30000);
        QCOMPARE(m_dock->session().latestFrame().samples, paused); // no pass past the target
        QTRY_VERIFY(m_dock->statusText().contains(QString("%1 spp").arg(paused)));
        // Raised again, it goes on and ends again.
        QSignalSpy again(&m_dock->session(), &PathTraceSession::finished);
        m_dock->setTargetSamples(paused + 1);
        QVERIFY(again.wait(60000));
        QTRY_VERIFY_WITH_TIMEOUT(!m_dock->session().running(), 30000);
        QCOMPARE(m_dock->session().latestFrame().samples, paused + 1);
        // Finished, then a lower target: finished again, no pass (the dock says done).
        QSignalSpy third(&m_dock->session(), &PathTraceSession::finished);
        m_dock->setTargetSamples(1);
        QVERIFY(third.wait(30000));
        QCOMPARE(m_dock->session().latestFrame().samples, paused + 1);
        QTRY_VERIFY(m_dock->statusText().contains("done"));
    }

    void aovViewsDenoiseAndSave()
    {
        QVERIFY(waitForSamples(2));
        const QImage beauty = m_dock->displayedImage();
        m_dock->setView(PathTraceLayer::Normal);
        const QImage normals = m_dock->displayedImage();
        QVERIFY(normals != beauty);
        m_dock->setView(PathTraceLayer::Radiance);
        m_dock->setDenoise(true);
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->statusText().contains("denoised with"), 60000);
        QTemporaryDir dir;
        const QString exr = dir.filePath("pt.exr"), png = dir.filePath("pt.png");
        QCOMPARE(m_dock->saveImage(exr), QString());
        QCOMPARE(m_dock->saveImage(png), QString());
        int w = 0, h = 0;
        const std::vector<float> back = readImageRgba(exr.toStdString(), &w, &h);
        QCOMPARE(w, m_dock->displayedImage().width());
        QCOMPARE(h, m_dock->displayedImage().height());
        bool positive = false;
        for (std::size_t i = 0; i < back.size(); i += 4)
            positive |= back[i] > 0.0f;
        QVERIFY(positive);
        QVERIFY(QFileInfo(png).size() > 0);
        m_dock->setDenoise(false);
    }

    void displayFollowsTheTonemapperWithoutRestart()
    {
        QVERIFY(waitForSamples(2));
        QTRY_VERIFY_WITH_TIMEOUT(!m_dock->session().running(), 60000);
        const PathTraceFrame frame = m_dock->session().latestFrame();
        const QImage aces = m_dock->displayedImage();
        RenderSettings agx = m_doc.scene().editor.render;
        agx.tonemapper = Tonemapper::Agx;
        agx.exposure = 2.0f;
        m_doc.setRenderSettings(agx);
        const QImage shown = m_dock->displayedImage();
        QVERIFY(shown != aces);
        QCOMPARE(m_dock->session().latestFrame().generation, frame.generation); // only the display changed
        // Every pixel is the CPU display transform of its radiance, as the viewport's shader gives it.
        int off = 0;
        for (int y = 0; y < frame.height; ++y)
            for (int x = 0; x < frame.width; ++x) {
                const std::size_t i = (std::size_t(y) * frame.width + x) * 3;
                const glm::vec3 want = displayColor({frame.radiance[i], frame.radiance[i + 1], frame.radiance[i + 2]}, 2.0f,
                                                    Tonemapper::Agx) * 255.0f;
                const QRgb got = shown.pixel(x, y);
                off += std::abs(qRed(got) - int(std::lround(want.r))) > 1 || std::abs(qGreen(got) - int(std::lround(want.g))) > 1;
            }
        QCOMPARE(off, 0);
        RenderSettings back = agx;
        back.tonemapper = Tonemapper::Aces;
        back.exposure = 1.0f;
        m_doc.setRenderSettings(back);
        QCOMPARE(m_dock->displayedImage(), aces);
    }

    void gpuBackendAccumulatesCloseToTheCpus()
    {
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->gpuState() == PathTraceDock::GpuState::Available ||
                                     m_dock->gpuState() == PathTraceDock::GpuState::Missing,
                                 60000);
        QVERIFY2(m_dock->gpuState() == PathTraceDock::GpuState::Available, qPrintable(m_dock->gpuDetail()));
        QVERIFY(m_dock->gpuChoiceEnabled());
        QVERIFY(m_dock->gpuChoiceToolTip().contains(m_dock->gpuDetail()));
        qInfo("GPU: %s", qPrintable(m_dock->gpuDetail()));
        m_dock->setTargetSamples(8);
        const PathTraceFrame cpu = traceOn(PathTraceBackend::Cpu);
        QCOMPARE(cpu.samples, 8);
        QCOMPARE(cpu.backend, PathTraceBackend::Cpu);

        // Switching starts over on the GPU, and the choice is remembered.
        const PathTraceFrame gpu = traceOn(PathTraceBackend::Gpu);
        QVERIFY(gpu.generation > cpu.generation);
        QCOMPARE(gpu.backend, PathTraceBackend::Gpu);
        QCOMPARE(gpu.samples, 8);
        QCOMPARE(m_dock->tracedBackend(), PathTraceBackend::Gpu);
        QVERIFY2(m_dock->statusText().startsWith("GPU: 8 spp"), qPrintable(m_dock->statusText()));
        QCOMPARE(QSettings().value("pathTrace/backend").toString(), QStringLiteral("gpu"));
        QCOMPARE(gpu.width, cpu.width);
        QCOMPARE(gpu.height, cpu.height);

        // Equal samples, the same estimator and random streams: the same image up to noise.
        const std::vector<double> rc = regionMeans(cpu, 3), rg = regionMeans(gpu, 3);
        double mc = 0.0, mg = 0.0, worst = 0.0;
        for (std::size_t r = 0; r < rc.size(); ++r) {
            mc += rc[r] / rc.size();
            mg += rg[r] / rg.size();
            worst = std::max(worst, std::abs(rg[r] - rc[r]) / (0.02 + rc[r]));
        }
        qInfo("8 spp, %dx%d: mean CPU %.4f GPU %.4f; worst region off by %.3f of the CPU's", cpu.width, cpu.height, mc,
              mg, worst);
        QVERIFY2(std::abs(mg - mc) <= 0.03 * mc, qPrintable(QString::number(mg / mc)));
        QVERIFY2(worst < 0.15, qPrintable(QString::number(worst)));

        // More samples asked for: the GPU film accumulates on (same generation).
        m_dock->setTargetSamples(12);
        QVERIFY(waitForSamples(12));
        QCOMPARE(m_dock->session().latestFrame().generation, gpu.generation);

        // Sorting the GPU's rays starts over and gives the same image, bit for bit (the sort
        // changes which thread takes a path, not its random numbers); it is remembered.
        QVERIFY(m_dock->sortRaysOffered());
        QVERIFY(!m_dock->tracedSortRays());
        m_dock->setTargetSamples(8);
        const std::uint64_t unsortedGeneration = m_dock->session().latestFrame().generation;
        m_dock->setSortRays(true);
        const PathTraceFrame sorted = finishedAfter(unsortedGeneration);
        QCOMPARE(sorted.samples, 8);
        QVERIFY(m_dock->tracedSortRays());
        QVERIFY(sorted.radiance == gpu.radiance);
        QCOMPARE(QSettings().value("pathTrace/sortRays").toBool(), true);
        m_dock->setSortRays(false);
        QVERIFY(finishedAfter(sorted.generation).samples == 8 && !m_dock->tracedSortRays());
        QCOMPARE(QSettings().value("pathTrace/sortRays").toBool(), false);

        // Another dock (a new editor session) starts on the remembered GPU backend.
        {
            PathTraceDock second(m_viewport.get(), &m_doc);
            second.setMaxWidth(24);
            second.setTargetSamples(1);
            second.show();
            QTRY_VERIFY_WITH_TIMEOUT(second.shownSamples() >= 1, 90000);
            QCOMPARE(second.session().latestFrame().backend, PathTraceBackend::Gpu);
        }

        // And back: the CPU starts over.
        m_dock->setTargetSamples(2);
        const PathTraceFrame back = traceOn(PathTraceBackend::Cpu);
        QVERIFY(back.generation > gpu.generation);
        QCOMPARE(back.backend, PathTraceBackend::Cpu);
        QCOMPARE(QSettings().value("pathTrace/backend").toString(), QStringLiteral("cpu"));
        QVERIFY(!m_dock->sortRaysOffered()); // the CPU does not sort
        QVERIFY(!m_dock->tracedSortRays());
    }

    void heatViewShowsTheTraversalCost()
    {
        m_dock->setTargetSamples(2);
        m_dock->setView(PathTraceLayer::Radiance);
        const PathTraceFrame plain = traceOn(PathTraceBackend::Cpu);
        QVERIFY(plain.heat.empty()); // not counted while nobody looks
        const QImage beauty = m_dock->displayedImage();
        m_dock->setView(PathTraceLayer::Heat); // restarts, counting
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->session().latestFrame().generation > plain.generation &&
                                     m_dock->shownSamples() >= 1 && !m_dock->session().latestFrame().heat.empty(),
                                 90000);
        const PathTraceFrame counted = m_dock->session().latestFrame();
        const QImage heat = m_dock->displayedImage();
        QVERIFY(!heat.isNull());
        QCOMPARE(heat.size(), beauty.size());
        QVERIFY(heat != beauty);
        QSet<QRgb> colours;
        for (int y = 0; y < heat.height(); ++y)
            for (int x = 0; x < heat.width(); ++x)
                colours.insert(heat.pixel(x, y));
        QVERIFY2(colours.size() > 8, qPrintable(QString::number(colours.size())));
        QVERIFY2(m_dock->statusText().contains("heat: mean"), qPrintable(m_dock->statusText()));
        auto* legend = m_dock->findChild<QWidget*>("pathTraceHeatLegend");
        QVERIFY(legend && legend->isVisible());

        // The GPU counts the same for the same camera rays.
        const PathTraceFrame gpu = traceOn(PathTraceBackend::Gpu);
        QCOMPARE(gpu.backend, PathTraceBackend::Gpu);
        QCOMPARE(gpu.heat.size(), counted.heat.size());
        double cpuNodes = 0.0, gpuNodes = 0.0;
        for (std::size_t i = 0; i < gpu.heat.size(); i += 2) {
            cpuNodes += counted.heat[i];
            gpuNodes += gpu.heat[i];
        }
        qInfo("heat view: mean nodes per camera ray CPU %.3f GPU %.3f", cpuNodes * 2 / counted.heat.size(),
              gpuNodes * 2 / gpu.heat.size());
        QVERIFY(cpuNodes > 0.0);
        QVERIFY2(std::abs(gpuNodes - cpuNodes) <= 0.01 * cpuNodes, qPrintable(QString::number(gpuNodes / cpuNodes)));

        // Back to beauty: no restart, the legend goes.
        const std::uint64_t generation = m_dock->session().latestFrame().generation;
        m_dock->setView(PathTraceLayer::Radiance);
        QVERIFY(!legend->isVisible());
        QTest::qWait(200);
        QCOMPARE(m_dock->session().latestFrame().generation, generation);
        m_dock->setBackend(PathTraceBackend::Cpu);
    }

    void cleanupTestCase()
    {
        m_dock.reset();
        m_viewport.reset();
    }
};

QTEST_MAIN(PathTraceDockTest)
#include "PathTraceDockTest.moc"
