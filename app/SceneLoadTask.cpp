#include "SceneLoadTask.h"

#include <QApplication>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QPointer>
#include <QProgressDialog>
#include <QThreadPool>

#include <memory>

namespace lucent {

namespace {
/// Shared by the worker and the UI thread; the worker writes `result` before it posts the
/// completion, the UI thread reads it only after that event ran.
struct LoadState
{
    ImportResult result;
    bool done = false;
    QPointer<QEventLoop> loop;
};
} // namespace

std::optional<ImportResult> SceneLoadTask::run(QWidget* parent, const QString& path)
{
    auto state = std::make_shared<LoadState>();
    const std::string file = QFile::encodeName(path).toStdString();
    QThreadPool::globalInstance()->start([state, file] {
        // Geometry now; textures decode afterwards, while the scene is already open (ImageDecodeQueue).
        state->result = SceneImporter::load(file, ImageDecoding::Deferred);
        QMetaObject::invokeMethod(
            qApp,
            [state] {
                state->done = true;
                if (state->loop)
                    state->loop->quit();
            },
            Qt::QueuedConnection);
    });

    QEventLoop loop;
    state->loop = &loop;
    QProgressDialog progress(tr("Opening \"%1\"...").arg(QFileInfo(path).fileName()), tr("Cancel"),
                             0, 0, parent);
    progress.setWindowTitle(tr("Opening Scene"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(400); // quick loads finish before it would flash up
    progress.setAutoReset(false);
    QObject::connect(&progress, &QProgressDialog::canceled, &loop, &QEventLoop::quit);
    if (!state->done)
        loop.exec();
    state->loop = nullptr;
    if (!state->done)
        return std::nullopt;
    return std::move(state->result);
}

} // namespace lucent
