// TEMPORARY (not part of the deliverable): drives the window for screenshots.
#include "MainWindow.h"
#include "SurfaceFormat.h"
#include "TestScenes.h"
#include "Viewport.h"
#include <QApplication>
#include <QProcess>
#include <QTest>
#include <QTranslator>
using namespace lucent;
static void shot(const char* name)
{
    QTest::qWait(2500);
    QProcess::execute("import", {"-window", "root", QString("/tmp/shots/%1.png").arg(name)});
}
int main(int argc, char** argv)
{
    setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QTranslator tr;
    if (argc > 1 && tr.load(argv[1]))
        app.installTranslator(&tr);
    MainWindow w;
    w.setInteractive(false);
    w.show();
    QTest::qWaitForWindowExposed(&w);
    w.document()->setSelectedNode(test::findNode(w.document()->scene(), "Blue box"));
    shot("select");
    w.viewport()->gizmo().setMode(Gizmo::Mode::Rotate);
    w.viewport()->update();
    shot("rotate");
    w.viewport()->gizmo().setMode(Gizmo::Mode::Scale);
    w.viewport()->update();
    w.document()->setSelectedNode(test::findNode(w.document()->scene(), "Gold sphere"));
    shot("scale");
    if (argc > 2) {
        w.openFile(argv[2]);
        w.viewport()->frameSelection();
        shot("file");
    }
    return 0;
}
