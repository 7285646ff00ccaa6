// The Charts dock (#8): QualityBenchJob runs `lucent bench quality` as a child on a snapshot of
// the scene seen through the viewport's view (every method measured, progress, cancel without
// leftovers, the bench's errors in words), and the dock charts and tabulates its records, keeps
// them marked stale when the scene is edited, saves them, and has its place in the window.
#include "ChartsDock.h"
#include "MainWindow.h"
#include "QualityBenchJob.h"
#include "SurfaceFormat.h"
#include "TimelineDock.h"
#include "Viewport.h"
#include "document/DefaultScene.h"
#include "quality/QualityChart.h"
#include "quality/QualityJson.h"

#include <QAbstractSeries>
#include <QAction>
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QXYSeries>

#include <glm/gtc/matrix_transform.hpp>

#include <csignal>
#include <map>
#include <memory>
#include <set>

using namespace lucent;

namespace {

RenderCamera viewFrom(const glm::vec3& eye)
{
    RenderCamera c;
    c.view = glm::lookAt(eye, glm::vec3(0.0f, 0.6f, 0.0f), glm::vec3(0, 1, 0));
    c.yfov = 0.8f;
    return c;
}

/// A stand-in bench: a shell script (the job passes it `bench quality ...`, which it ignores).
QString writeScript(const QString& path, const QByteArray& body)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write("#!/bin/sh\n" + body);
    f.close();
    f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    return path;
}

QStringList entries(const QString& dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
}

/// Records per chart curve, as QualityChart names its series.
std::map<QString, int> recordsPerCurve(const std::vector<QualityRecord>& records)
{
    std::map<QString, int> out;
    for (const QualityRecord& r : records)
        ++out[QualityChart::curveName(r.method, r.backend)];
    return out;
}

} // namespace

class ChartsDockTest : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;

    QualityBenchOptions tiny(const RenderCamera& view) const
    {
        QualityBenchOptions o;
        o.quick = true;
        o.width = 64;
        o.height = 36;
        o.referenceSpp = 16;
        o.cacheDir = m_dir.filePath(QStringLiteral("cache"));
        o.viewCamera = view;
        return o;
    }
    std::unique_ptr<QualityBenchJob> job()
    {
        auto j = std::make_unique<QualityBenchJob>();
        j->setProgram(QStringLiteral(LUCENT_BINARY));
        return j;
    }
    std::unique_ptr<MainWindow> showWindow()
    {
        auto w = std::make_unique<MainWindow>();
        w->setInteractive(false);
        w->chartsDock()->job()->setProgram(QStringLiteral(LUCENT_BINARY));
        w->chartsDock()->setCacheDir(m_dir.filePath(QStringLiteral("dock-cache")));
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get()))
            qWarning("window not exposed");
        return w;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_widgets_charts"));
        QSettings().clear();
        QVERIFY(m_dir.isValid());
    }

    void jobMeasuresEveryMethodThroughTheView()
    {
        auto j = job();
        QSignalSpy progress(j.get(), &QualityBenchJob::progress);
        QSignalSpy finished(j.get(), &QualityBenchJob::finished);
        QVERIFY(j->start(makeDefaultScene(), tiny(viewFrom({2.5f, 1.5f, 3.0f}))));
        QVERIFY(!j->start(makeDefaultScene(), tiny(viewFrom({2.5f, 1.5f, 3.0f})))); // one at a time
        const QString temporary = j->temporaryPath();
        QVERIFY(QFileInfo(temporary).isDir());
        QVERIFY(finished.wait(240000));
        QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(1).toString()));
        QCOMPARE(j->outcome(), QualityBenchJob::Outcome::Succeeded);
        std::set<std::string> methods;
        for (const QualityRecord& r : j->records())
            methods.insert(r.method);
        QCOMPARE(methods, (std::set<std::string>{"raster", "vxgi", "pt", "pt-denoised"}));
        // Rows counted to the end, the reference first.
        const int rows = int(j->records().size());
        QVERIFY(progress.size() >= rows + 1);
        QCOMPARE(progress.last().at(0).toInt(), rows);
        QCOMPARE(progress.last().at(1).toInt(), rows);
        bool reference = false;
        for (const QList<QVariant>& p : progress)
            reference |= p.at(0).toInt() == 0 && p.at(2).toString() == QStringLiteral("reference rendering");
        QVERIFY(reference);
        // The bench looked through the view's node.
        QCOMPARE(j->cameraName(), QStringLiteral("Viewport view"));
        const QStringList args = j->arguments();
        const int camera = int(args.indexOf(QStringLiteral("--camera")));
        QVERIFY(camera >= 0 && args.at(camera + 1) == QStringLiteral("Viewport view"));
        QVERIFY(args.contains(QStringLiteral("--quick")));
        QVERIFY2(j->output().contains(QStringLiteral("camera: \"Viewport view\"")), qPrintable(j->output()));
        QVERIFY(!QFileInfo::exists(temporary));
    }

    void anotherViewMeasuresAnotherImage()
    {
        // Two views of one scene: other references, other errors; the same view again: the
        // cached reference and the same errors.
        auto measure = [&](const glm::vec3& eye, QString* output) {
            auto j = job();
            QSignalSpy finished(j.get(), &QualityBenchJob::finished);
            if (!j->start(makeDefaultScene(), tiny(viewFrom(eye))) || !finished.wait(240000) ||
                !finished.first().at(0).toBool())
                return std::vector<QualityRecord>{};
            *output = j->output();
            return j->records();
        };
        QString outA, outB, outAgain;
        const std::vector<QualityRecord> a = measure({2.5f, 1.5f, 3.0f}, &outA);
        const std::vector<QualityRecord> b = measure({-3.5f, 2.5f, 1.0f}, &outB);
        const std::vector<QualityRecord> again = measure({2.5f, 1.5f, 3.0f}, &outAgain);
        QVERIFY(!a.empty() && a.size() == b.size() && a.size() == again.size());
        QVERIFY(outB.contains(QStringLiteral("reference: rendered")));
        QVERIFY(outAgain.contains(QStringLiteral("reference: read from cache")));
        QCOMPARE(a[0].method, std::string("raster"));
        QVERIFY(a[0].rmse != b[0].rmse);
        QVERIFY(a[0].flip != b[0].flip);
        for (std::size_t i = 0; i < a.size(); ++i) {
            QualityRecord x = a[i], y = again[i];
            x.seconds = y.seconds = 0.0;
            QVERIFY2(x == y, (x.method + " " + x.setting).c_str());
        }
    }

    void cancelLeavesNoChildAndNoFiles()
    {
        // A reference that takes minutes: cancelled while it renders.
        QualityBenchOptions o = tiny(viewFrom({2.5f, 1.5f, 3.0f}));
        o.quick = false;
        o.width = 320;
        o.height = 180;
        o.referenceSpp = 65536;
        o.cacheDir = m_dir.filePath(QStringLiteral("cancel-cache"));
        auto j = job();
        QSignalSpy progress(j.get(), &QualityBenchJob::progress);
        QSignalSpy finished(j.get(), &QualityBenchJob::finished);
        QVERIFY(j->start(makeDefaultScene(), o));
        const QString temporary = j->temporaryPath();
        QVERIFY(QTest::qWaitFor([&] { return !progress.isEmpty() && progress.last().at(1).toInt() > 0; }, 60000));
        QCOMPARE(progress.last().at(2).toString(), QStringLiteral("reference rendering"));
        const qint64 pid = j->processId();
        QVERIFY(pid > 0);
        QVERIFY(::kill(pid_t(pid), 0) == 0);
        j->cancel();
        QVERIFY(finished.wait(20000));
        QVERIFY(!finished.first().at(0).toBool());
        QCOMPARE(j->outcome(), QualityBenchJob::Outcome::Cancelled);
        QVERIFY(finished.first().at(1).toString().contains(QStringLiteral("cancelled")));
        QVERIFY(j->records().empty());
        QVERIFY(::kill(pid_t(pid), 0) != 0); // stopped and reaped
        QVERIFY(!QFileInfo::exists(temporary));
        QCOMPARE(entries(o.cacheDir), QStringList()); // no half reference
    }

    void aFailingBenchSaysWhy()
    {
        auto j = job();
        QSignalSpy finished(j.get(), &QualityBenchJob::finished);
        j->setProgram(writeScript(m_dir.filePath(QStringLiteral("fail.sh")),
                                  "echo 'progress 0/9 reference rendering' >&2\n"
                                  "echo 'lucent bench quality: error: the GPU path tracer needs OpenGL 4.5' >&2\n"
                                  "exit 1\n"));
        QVERIFY(j->start(makeDefaultScene(), tiny(viewFrom({1, 1, 3}))));
        const QString temporary = j->temporaryPath();
        QVERIFY(finished.wait(30000));
        QVERIFY(!finished.last().at(0).toBool());
        QCOMPARE(j->outcome(), QualityBenchJob::Outcome::Failed);
        QCOMPARE(finished.last().at(1).toString(), QStringLiteral("the GPU path tracer needs OpenGL 4.5"));
        QVERIFY(!QFileInfo::exists(temporary));

        j->setProgram(QStringLiteral("/bin/false"));
        QVERIFY(j->start(makeDefaultScene(), tiny(viewFrom({1, 1, 3}))));
        QVERIFY(finished.wait(30000));
        QVERIFY2(finished.last().at(1).toString().contains(QStringLiteral("exit code 1")),
                 qPrintable(finished.last().at(1).toString()));

        // Succeeded without records: not a success.
        j->setProgram(QStringLiteral("/bin/true"));
        QVERIFY(j->start(makeDefaultScene(), tiny(viewFrom({1, 1, 3}))));
        QVERIFY(finished.wait(30000));
        QVERIFY(!finished.last().at(0).toBool());
        QVERIFY2(finished.last().at(1).toString().contains(QStringLiteral("records")),
                 qPrintable(finished.last().at(1).toString()));

        j->setProgram(m_dir.filePath(QStringLiteral("no-such-lucent")));
        QVERIFY(j->start(makeDefaultScene(), tiny(viewFrom({1, 1, 3}))));
        QVERIFY(finished.wait(30000));
        QVERIFY(finished.last().at(1).toString().contains(QStringLiteral("Could not start")));

        QualityBenchOptions small = tiny(viewFrom({1, 1, 3}));
        small.width = 8;
        QVERIFY(j->start(makeDefaultScene(), small));
        QVERIFY(finished.isEmpty() == false);
        QVERIFY(finished.wait(5000));
        QVERIFY(finished.last().at(1).toString().contains(QStringLiteral("8x36")));
        QVERIFY(j->arguments().isEmpty()); // no bench ran
    }

    void dockHasItsPlaceAndRemembersIt()
    {
        QSettings().clear();
        auto window = showWindow();
        ChartsDock* dock = window->chartsDock();
        QCOMPARE(window->findChild<QDockWidget*>(QStringLiteral("chartsDock")), static_cast<QDockWidget*>(dock));
        QVERIFY(!dock->isVisible()); // hidden until asked for
        QAction* toggle = window->findChild<QAction*>(QStringLiteral("toggle_chartsDock"));
        QVERIFY(toggle);
        toggle->trigger();
        QVERIFY(dock->isVisible());
        QCOMPARE(window->dockWidgetArea(dock), Qt::BottomDockWidgetArea);
        QVERIFY(window->tabifiedDockWidgets(dock).contains(static_cast<QDockWidget*>(window->timelineDock())));
        QVERIFY(!dock->visibleRegion().isEmpty()); // raised, not behind the timeline's tab
        window->saveLayout();
        // Its choices are remembered too.
        dock->modeBox()->setCurrentIndex(dock->modeBox()->findData(false));
        dock->sizeBox()->setCurrentIndex(1);
        dock->referenceBox()->setValue(333);
        dock->metricBox()->setCurrentIndex(dock->metricBox()->findData(QStringLiteral("ssim")));
        auto second = showWindow();
        QVERIFY(second->chartsDock()->isVisible());
        QCOMPARE(second->chartsDock()->modeBox()->currentData().toBool(), false);
        QCOMPARE(second->chartsDock()->sizeBox()->currentData().toSize(), QSize(160, 90));
        QCOMPARE(second->chartsDock()->referenceBox()->value(), 333);
        QCOMPARE(second->chartsDock()->metric(), QualityMetric::OneMinusSsim);
        second->findChild<QAction*>(QStringLiteral("actionResetLayout"))->trigger();
        QVERIFY(!second->chartsDock()->isVisible());
        QSettings().clear();
    }

    void dockChartsWhatItMeasured()
    {
        QSettings().clear();
        auto window = showWindow();
        ChartsDock* dock = window->chartsDock();
        dock->show();
        dock->raise();
        QSignalSpy frames(window->viewport(), &Viewport::frameRendered);
        window->viewport()->update();
        QVERIFY(frames.wait(20000)); // the viewport framed its scene: our view is not replaced
        const RenderCamera view = viewFrom({-2.0f, 1.8f, 3.5f});
        window->viewport()->cameraController().setCamera(view, 3.0f);
        const RenderCamera seen = window->viewport()->cameraController().camera();

        QVERIFY(dock->records().empty());
        QVERIFY(!dock->cancelButton()->isEnabled());
        dock->sizeBox()->setCurrentIndex(0); // 64 x 36
        dock->referenceBox()->setValue(16);
        QCOMPARE(dock->modeBox()->currentData().toBool(), true);
        QSignalSpy done(dock, &ChartsDock::measurementFinished);
        QTest::mouseClick(dock->measureButton(), Qt::LeftButton);
        QVERIFY(dock->job()->isRunning());
        QVERIFY(!dock->measureButton()->isEnabled());
        QVERIFY(dock->cancelButton()->isEnabled());
        QVERIFY(QTest::qWaitFor([&] { return dock->statusText().contains(QStringLiteral("row ")); }, 240000));
        QVERIFY2(dock->statusText().contains(QStringLiteral(" of ")), qPrintable(dock->statusText()));
        QVERIFY(done.wait(240000));
        QVERIFY2(done.first().at(0).toBool(), qPrintable(dock->statusText()));
        QVERIFY(dock->job()->options().viewCamera.has_value());
        QVERIFY(*dock->job()->options().viewCamera == seen);
        QVERIFY(dock->job()->output().contains(QStringLiteral("camera: \"Viewport view\"")));
        QVERIFY(dock->measureButton()->isEnabled());
        QVERIFY2(dock->statusText().startsWith(QStringLiteral("Measured %1 rows").arg(dock->records().size())),
                 qPrintable(dock->statusText()));

        // The chart: one series per (method, backend), a point per record, at its time and error.
        const std::vector<QualityRecord>& records = dock->records();
        QVERIFY(records.size() >= 8);
        auto checkChart = [&](QualityMetric metric) {
            auto* view = qobject_cast<QChartView*>(dock->chartView());
            QVERIFY(view);
            std::map<QString, int> points;
            for (QAbstractSeries* s : view->chart()->series()) {
                auto* xy = qobject_cast<QXYSeries*>(s);
                QVERIFY(xy);
                points[s->name()] = int(xy->count());
                for (const QPointF& p : xy->points()) {
                    bool found = false;
                    for (const QualityRecord& r : records)
                        found |= QualityChart::curveName(r.method, r.backend) == s->name() && r.seconds == p.x() &&
                                 QualityChart::errorOf(r, metric) == p.y();
                    QVERIFY2(found, qPrintable(s->name()));
                }
            }
            QCOMPARE(points, recordsPerCurve(records));
        };
        checkChart(QualityMetric::RelMse);
        // The table: a row per record; the metric column follows the chooser.
        QTableWidget* table = dock->table();
        QCOMPARE(table->rowCount(), int(records.size()));
        QCOMPARE(table->item(0, ChartsDock::ColumnMethod)->text(), QString::fromStdString(records[0].method));
        QCOMPARE(table->item(0, ChartsDock::ColumnError)->text(), QString::number(records[0].relmse, 'g', 4));
        dock->metricBox()->setCurrentIndex(dock->metricBox()->findData(QStringLiteral("flip")));
        QCOMPARE(dock->metric(), QualityMetric::Flip);
        QCOMPARE(table->horizontalHeaderItem(ChartsDock::ColumnError)->text(), QualityChart::metricTitle(QualityMetric::Flip));
        QCOMPARE(table->item(0, ChartsDock::ColumnError)->text(), QString::number(records[0].flip, 'g', 4));
        checkChart(QualityMetric::Flip);
        QVERIFY(!dock->statusText().contains(QStringLiteral("changed")));

        // Saved as JSON and PNG.
        const QString json = m_dir.filePath(QStringLiteral("dock.json"));
        QCOMPARE(dock->saveRecords(json), QString());
        std::vector<QualityRecord> back;
        std::string error;
        QVERIFY(QualityJson::read(json.toStdString(), &back, &error));
        QVERIFY(back == records);
        const QString png = m_dir.filePath(QStringLiteral("dock.png"));
        QCOMPARE(dock->saveChart(png), QString());
        QVERIFY(!QImage(png).isNull());
        // Grabbed for a look at the dock as a user sees it.
        if (const QByteArray shot = qgetenv("LUCENT_CHARTS_SCREENSHOT"); !shot.isEmpty())
            window->grab().save(QString::fromLocal8Bit(shot));

        // The view moves: the results stay, marked as measured through another view.
        QVERIFY(!dock->viewMoved());
        window->viewport()->update();
        QVERIFY(frames.wait(20000));
        QVERIFY2(!dock->viewMoved(), "a frame of the same view is not a move");
        window->viewport()->cameraController().setCamera(viewFrom({-1.0f, 1.8f, 3.5f}), 3.0f);
        window->viewport()->update();
        QVERIFY(QTest::qWaitFor([&] { return dock->viewMoved(); }, 20000));
        QVERIFY2(dock->statusText().contains(QStringLiteral("the view moved since this was measured")),
                 qPrintable(dock->statusText()));
        QVERIFY(!dock->isStale());

        // An edit: the results stay, marked stale; a rename does not count.
        Document* doc = window->document();
        const NodeId id = doc->scene().roots.front();
        doc->setNodeName(id, "Renamed");
        QVERIFY(!dock->isStale());
        Transform t = doc->scene().node(id)->transform;
        t.translation.x += 0.5f;
        doc->setNodeTransform(id, t);
        QVERIFY(dock->isStale());
        QVERIFY2(dock->statusText().contains(QStringLiteral("the scene changed since this was measured")),
                 qPrintable(dock->statusText()));
        QCOMPARE(dock->records().size(), records.size());
        QCOMPARE(table->rowCount(), int(records.size()));

        // A failing bench: its words in the status line, the old results kept.
        dock->job()->setProgram(writeScript(m_dir.filePath(QStringLiteral("dockfail.sh")),
                                            "echo 'lucent bench quality: error: out of GPU memory' >&2\nexit 1\n"));
        QTest::mouseClick(dock->measureButton(), Qt::LeftButton);
        QVERIFY(done.wait(30000));
        QVERIFY(!done.last().at(0).toBool());
        QVERIFY2(dock->statusText().contains(QStringLiteral("out of GPU memory")), qPrintable(dock->statusText()));
        QCOMPARE(dock->records().size(), records.size());
        QSettings().clear();
    }

    void dockCancelStopsTheBench()
    {
        QSettings().clear();
        auto window = showWindow();
        ChartsDock* dock = window->chartsDock();
        dock->show();
        dock->setCacheDir(m_dir.filePath(QStringLiteral("dock-cancel-cache")));
        dock->referenceBox()->setValue(65536);
        QSignalSpy progress(dock->job(), &QualityBenchJob::progress);
        QSignalSpy done(dock, &ChartsDock::measurementFinished);
        dock->measure();
        QVERIFY(QTest::qWaitFor([&] { return !progress.isEmpty() && progress.last().at(1).toInt() > 0; }, 60000));
        QVERIFY2(dock->statusText().contains(QStringLiteral("reference")), qPrintable(dock->statusText()));
        const qint64 pid = dock->job()->processId();
        QTest::mouseClick(dock->cancelButton(), Qt::LeftButton);
        QVERIFY(done.wait(20000));
        QVERIFY(!done.first().at(0).toBool());
        QVERIFY2(dock->statusText().contains(QStringLiteral("cancelled")), qPrintable(dock->statusText()));
        QVERIFY(::kill(pid_t(pid), 0) != 0);
        QVERIFY(dock->measureButton()->isEnabled());
        QVERIFY(dock->records().empty());
        QSettings().clear();
    }
};

int main(int argc, char** argv)
{
    lucent::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    ChartsDockTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ChartsDockTest.moc"
