// Help > Memory Report's dialog over a live viewport: its table is the renderer's report, and
// it follows a scene change (the next frame refreshes it) to the new scene's figures.
#include "MemoryReportDialog.h"
#include "Renderer.h"
#include "Viewport.h"
#include "document/DefaultScene.h"
#include "document/Document.h"

#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include <memory>

using namespace lucent;

class MemoryReportDialogTest : public QObject
{
    Q_OBJECT
    Document m_doc;
    std::unique_ptr<Viewport> m_viewport;

    bool frame()
    {
        QSignalSpy swapped(m_viewport.get(), &QOpenGLWidget::frameSwapped);
        m_viewport->update();
        return swapped.wait(60000);
    }

private slots:
    void tableFollowsTheScene()
    {
        m_doc.reset(makeDefaultScene(), QString());
        m_viewport = std::make_unique<Viewport>(&m_doc);
        m_viewport->resize(320, 240);
        m_viewport->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_viewport.get()));
        QTRY_VERIFY_WITH_TIMEOUT(m_viewport->renderer() != nullptr, 30000);
        QVERIFY(frame());

        MemoryReportDialog dialog(m_viewport.get());
        dialog.show();
        const auto* table = dialog.findChild<QTableWidget*>(QStringLiteral("memoryTable"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), MemoryReport::kCount + 1);
        const MemoryReport live = m_viewport->renderer()->memoryReport();
        QCOMPARE(dialog.report()[MemorySubsystem::Geometry].gpuBytes, live[MemorySubsystem::Geometry].gpuBytes);
        QVERIFY(live[MemorySubsystem::Geometry].gpuBytes > 0);
        // The G-buffer row as shown, in MiB with two decimals.
        const std::size_t targets = live[MemorySubsystem::RenderTargets].gpuBytes;
        QVERIFY(targets > 0);
        QCOMPARE(table->item(int(MemorySubsystem::RenderTargets), 2)->text(),
                 QString::number(double(targets) / (1024.0 * 1024.0), 'f', 2));
        const std::size_t before = dialog.report()[MemorySubsystem::Geometry].cpuBytes;

        // An empty document: after the next frame the dialog shows the geometry gone.
        m_doc.reset(Scene{}, QString());
        QVERIFY(frame());
        QTRY_VERIFY_WITH_TIMEOUT(dialog.report()[MemorySubsystem::Geometry].cpuBytes < before / 10, 10000);
        QCOMPARE(dialog.report()[MemorySubsystem::Geometry].gpuBytes,
                 m_viewport->renderer()->memoryReport()[MemorySubsystem::Geometry].gpuBytes);
    }
};

QTEST_MAIN(MemoryReportDialogTest)
#include "MemoryReportDialogTest.moc"
