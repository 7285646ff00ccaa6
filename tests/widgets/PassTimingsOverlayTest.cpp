// View > Pass Timings under Xvfb: the Dear ImGui window changes the viewport's pixels in its
// top-right corner and nowhere else, turned off the image is the one before, and the View
// menu's action (Ctrl+Shift+P, no other action on it) switches it and is remembered.
#include "MainWindow.h"
#include "Renderer.h"
#include "Viewport.h"
#include "document/DefaultScene.h"
#include "document/Document.h"

#include <QAction>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <memory>

using namespace lucent;

namespace {
/// Pixels that differ between two images of one size, inside `inside` or (inverted) outside it.
int differing(const QImage& a, const QImage& b, const QRect& rect, bool inside)
{
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (rect.contains(x, y) == inside && a.pixel(x, y) != b.pixel(x, y))
                ++n;
    return n;
}
} // namespace

class PassTimingsOverlayTest : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_widgets_pass_timings"));
        QSettings().clear();
    }

    void overlayChangesOnlyItsCorner()
    {
        Document doc;
        doc.reset(makeDefaultScene(), QString());
        Viewport viewport(&doc);
        viewport.resize(480, 320);
        viewport.show();
        QVERIFY(QTest::qWaitForWindowExposed(&viewport));
        QTRY_VERIFY_WITH_TIMEOUT(viewport.renderer() != nullptr, 30000);
        const QImage before = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        QCOMPARE(viewport.passTimingsRect(), QRect());

        viewport.setPassTimingsShown(true);
        viewport.grabFramebuffer(); // a frame whose timings the next one shows
        const QImage on = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const QRect rect = viewport.passTimingsRect();
        QVERIFY2(!rect.isEmpty(), "the overlay drew no window");
        // Top right: against the right edge (an 8 px margin), near the top, well inside the image.
        QVERIFY2(rect.right() > on.width() - 20 && rect.top() < 20, qPrintable(QStringLiteral("%1,%2 %3x%4")
                     .arg(rect.x()).arg(rect.y()).arg(rect.width()).arg(rect.height())));
        QVERIFY(rect.width() < on.width() && rect.height() < on.height());
        // The table's text and bars: a good part of the window's pixels change.
        QVERIFY2(differing(before, on, rect, true) > rect.width() * rect.height() / 10,
                 "the window barely changed its corner");
        QCOMPARE(differing(before, on, rect, false), 0);

        viewport.setPassTimingsShown(false);
        const QImage off = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        QCOMPARE(viewport.passTimingsRect(), QRect());
        QCOMPARE(differing(before, off, QRect(), false), 0);
    }

    void viewMenuActionSwitchesAndIsRemembered()
    {
        QSettings().clear();
        {
            MainWindow window;
            window.setInteractive(false);
            auto* action = window.findChild<QAction*>(QStringLiteral("passTimings"));
            QVERIFY(action && action->isCheckable());
            QVERIFY(!action->isChecked());
            QVERIFY(!window.viewport()->passTimingsShown());
            const QKeySequence key(Qt::CTRL | Qt::SHIFT | Qt::Key_P);
            QCOMPARE(action->shortcut(), key);
            int owners = 0;
            for (const QAction* a : window.findChildren<QAction*>())
                owners += a->shortcuts().contains(key) ? 1 : 0;
            QCOMPARE(owners, 1);
            action->trigger();
            QVERIFY(window.viewport()->passTimingsShown());
            QCOMPARE(QSettings().value(QStringLiteral("viewport/passTimings")).toBool(), true);
        }
        MainWindow again;
        again.setInteractive(false);
        QVERIFY(again.findChild<QAction*>(QStringLiteral("passTimings"))->isChecked());
        QVERIFY(again.viewport()->passTimingsShown());
        QSettings().clear();
    }
};

QTEST_MAIN(PassTimingsOverlayTest)
#include "PassTimingsOverlayTest.moc"
