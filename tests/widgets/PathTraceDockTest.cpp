// The path-trace dock: traces the viewport's view to a target sample count and stops, starts
// over when the scene or the camera changes, pauses, shows the AOVs, denoises, saves EXR and PNG.
#include "PathTraceDock.h"
#include "PathTraceImageView.h"
#include "Viewport.h"
#include "commands/SetTransformCommand.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "ImageFile.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QFileInfo>
#include <QSignalSpy>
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
    void initTestCase()
    {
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
        m_dock->restart();
        QVERIFY(waitForSamples(1));
        m_dock->setRunning(false);
        QTest::qWait(400); // a pass in flight may still land
        const int paused = m_dock->shownSamples();
        QTest::qWait(600);
        QCOMPARE(m_dock->shownSamples(), paused);
        QVERIFY(m_dock->statusText().contains("paused"));
        m_dock->setRunning(true);
        QVERIFY(waitForSamples(paused + 1));
        m_dock->setTargetSamples(m_dock->shownSamples() + 1);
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

    void cleanupTestCase()
    {
        m_dock.reset();
        m_viewport.reset();
    }
};

QTEST_MAIN(PathTraceDockTest)
#include "PathTraceDockTest.moc"
