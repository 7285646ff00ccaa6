// The path-trace dock where the GPU cannot trace: run by ctest with a GL version below 4.5
// (MESA_GL_VERSION_OVERRIDE) and again without any EGL driver (__EGL_VENDOR_LIBRARY_FILENAMES),
// the GPU choice is disabled with the reason as its tooltip and the CPU traces, although the
// saved choice asks for the GPU (and keeps asking: another machine may have one).
#include "PathTraceDock.h"
#include "Viewport.h"
#include "document/DefaultScene.h"
#include "document/Document.h"

#include <QSettings>
#include <QStandardPaths>
#include <QTest>

using namespace lucent;

class PathTraceDockNoGpuTest : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTestsNoGpu"));
    }

    void unavailableGpuFallsBackToTheCpu()
    {
        QSettings().setValue(QStringLiteral("pathTrace/backend"), QStringLiteral("gpu"));
        Document doc;
        doc.reset(makeDefaultScene(), QString());
        Viewport viewport(&doc); // never shown: it builds its scene on the CPU
        viewport.resize(320, 240);
        PathTraceDock dock(&viewport, &doc);
        dock.setMaxWidth(32);
        dock.setTargetSamples(2);
        dock.resize(320, 280);
        dock.show();
        QTRY_VERIFY_WITH_TIMEOUT(dock.gpuState() == PathTraceDock::GpuState::Missing ||
                                     dock.gpuState() == PathTraceDock::GpuState::Available,
                                 60000);
        QVERIFY2(dock.gpuState() == PathTraceDock::GpuState::Missing,
                 "the GPU was found: does this driver ignore the test's environment?");
        qInfo("GPU: %s", qPrintable(dock.gpuDetail()));
        QVERIFY(dock.gpuDetail().contains("OpenGL 4.5"));
        QVERIFY(!dock.gpuChoiceEnabled());
        QCOMPARE(dock.gpuChoiceToolTip(), QStringLiteral("The GPU cannot trace: %1").arg(dock.gpuDetail()));
        QCOMPARE(dock.findChild<QWidget*>("pathTraceBackend")->toolTip(), dock.gpuChoiceToolTip());

        QTRY_VERIFY_WITH_TIMEOUT(dock.shownSamples() >= 2, 90000);
        QCOMPARE(dock.session().latestFrame().backend, PathTraceBackend::Cpu);
        QCOMPARE(dock.tracedBackend(), PathTraceBackend::Cpu);
        QVERIFY2(dock.statusText().startsWith("CPU: 2 spp"), qPrintable(dock.statusText()));
        // Asking again changes nothing: no restart, still the CPU.
        const std::uint64_t generation = dock.session().latestFrame().generation;
        dock.setBackend(PathTraceBackend::Gpu);
        QTest::qWait(300);
        QCOMPARE(dock.session().latestFrame().generation, generation);
        QCOMPARE(dock.tracedBackend(), PathTraceBackend::Cpu);
        QCOMPARE(QSettings().value("pathTrace/backend").toString(), QStringLiteral("gpu"));
    }
};

QTEST_MAIN(PathTraceDockNoGpuTest)
#include "PathTraceDockNoGpuTest.moc"
