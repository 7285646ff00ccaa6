#include "VideoExportJob.h"

#include "ChildProcess.h"

#include "SceneSnapshot.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>

#include <cmath>
#include <filesystem>

namespace lucent {

namespace {
const char* const kVideoName = "video.mp4";
const QLatin1String kStagingPattern("/.lucent-export-XXXXXX");
constexpr int kKeptErrorLines = 20;

std::filesystem::path fsPath(const QString& path) { return std::filesystem::path(QFile::encodeName(path).toStdString()); }

/// Renames `from` to `to`, replacing a file there (QFile::rename refuses to).
QString renameReplacing(const QString& from, const QString& to)
{
    std::error_code ec;
    std::filesystem::rename(fsPath(from), fsPath(to), ec);
    return ec ? QCoreApplication::translate("lucent::VideoExportJob", "Could not move the export to \"%1\": %2")
                    .arg(to, QString::fromStdString(ec.message()))
              : QString();
}
} // namespace

VideoExportJob::VideoExportJob(QObject* parent) : QObject(parent)
{
    // Long enough for a frame of the rasterizer to end cleanly; a path-traced frame may take
    // minutes, and Cancel should not. The staging folder makes the kill leave nothing either.
    m_killTimer.setSingleShot(true);
    m_killTimer.setInterval(5000);
    connect(&m_killTimer, &QTimer::timeout, this, [this] {
        if (m_process && m_process->state() != QProcess::NotRunning)
            m_process->kill();
    });
}

VideoExportJob::~VideoExportJob()
{
    // The editor is closing: stop the exporter rather than leave it running without us.
    ChildProcess::stop(m_process, this);
    if (m_snapshotThread) {
        m_snapshotThread->wait();
        delete m_snapshotThread;
    }
    m_stagingDir.reset(); // before the folder it may sit in
    if (m_running && m_createdOutputFolder)
        QDir().rmdir(m_options.output);
}

QString VideoExportJob::program() const
{
    return m_program.isEmpty() ? QCoreApplication::applicationDirPath() + QStringLiteral("/lucent") : m_program;
}

QStringList VideoExportJob::temporaryPaths() const
{
    QStringList paths;
    for (const auto* dir : {m_snapshotDir.get(), m_stagingDir.get()})
        if (dir)
            paths << dir->path();
    return paths;
}

bool VideoExportJob::start(const Scene& scene, const VideoExportOptions& options)
{
    if (m_running)
        return false;
    m_running = true;
    ++m_generation;
    m_cancelRequested = false;
    m_outcome = Outcome::None;
    m_options = options;
    m_lastDone = -1;
    m_total = 0;
    m_errorLines.clear();
    m_stderrPending.clear();
    m_createdOutputFolder = false;
    m_arguments.clear();

    if (options.animation >= int(scene.animations.size())) {
        failLater(tr("The scene has no animation %1.").arg(options.animation));
        return true;
    }
    int end = options.endFrame;
    if (end < 0) {
        // As `lucent video` counts the whole clip: frames at 0, 1/fps, ... before its end.
        if (options.animation < 0) {
            failLater(tr("A still scene needs a frame range."));
            return true;
        }
        const double duration = scene.animations[std::size_t(options.animation)].duration();
        end = std::max(1, int(std::lround(duration * options.fps)));
    }
    if (options.firstFrame < 0 || end <= options.firstFrame) {
        failLater(tr("The frame range %1 to %2 holds no frame.").arg(options.firstFrame).arg(end - 1));
        return true;
    }
    m_options.endFrame = end;
    m_total = end - options.firstFrame;

    // The staging folder sits beside the target so that the final move is a rename.
    const QFileInfo target(options.output);
    QString stagingParent;
    if (options.output.isEmpty()) {
        failLater(tr("No output was given."));
        return true;
    }
    if (options.imageSequence) {
        if (!target.exists()) {
            if (!QDir().mkpath(options.output)) {
                failLater(tr("Could not create the folder \"%1\".").arg(options.output));
                return true;
            }
            m_createdOutputFolder = true;
        } else if (!target.isDir()) {
            failLater(tr("\"%1\" is a file, not a folder for the frames.").arg(options.output));
            return true;
        }
        stagingParent = options.output;
    } else {
        if (target.isDir()) {
            failLater(tr("\"%1\" is a folder: name a video file.").arg(options.output));
            return true;
        }
        stagingParent = target.absolutePath();
        if (!QFileInfo(stagingParent).isDir()) {
            failLater(tr("The folder \"%1\" does not exist.").arg(stagingParent));
            return true;
        }
    }
    m_stagingDir = std::make_unique<QTemporaryDir>(stagingParent + kStagingPattern);
    if (!m_stagingDir->isValid()) {
        failLater(tr("Cannot write in \"%1\": %2").arg(stagingParent, m_stagingDir->errorString()));
        return true;
    }
    m_snapshotDir = std::make_unique<QTemporaryDir>();
    if (!m_snapshotDir->isValid()) {
        failLater(tr("Cannot make a temporary folder: %1").arg(m_snapshotDir->errorString()));
        return true;
    }

    // The copy: edits after this moment are not in the video. Written on a worker: a large
    // scene's images take a while to pack, and the editor stays usable.
    auto snapshot = std::make_shared<Scene>(scene);
    if (m_options.viewCamera) {
        // A name no node or camera of the scene has, for `lucent video --camera`.
        m_options.camera = QString::fromStdString(SceneSnapshot::freeCameraName(*snapshot));
    }
    const std::string path = QFile::encodeName(m_snapshotDir->filePath(QStringLiteral("scene.glb"))).toStdString();
    m_snapshotError = std::make_shared<std::string>();
    m_snapshotThread = QThread::create([snapshot, options = m_options, path, error = m_snapshotError] {
        *error = writeSnapshot(*snapshot, options, path);
    });
    connect(m_snapshotThread, &QThread::finished, this, &VideoExportJob::onSnapshotWritten);
    m_snapshotThread->start();
    emit progress(0, m_total, -1.0);
    return true;
}

std::string VideoExportJob::writeSnapshot(Scene& scene, const VideoExportOptions& options, const std::string& path)
{
    // What the exporter has no option for is said by the scene itself: without a clip it has
    // no animations (the exporter would take the first), framed it has no cameras (it would
    // look through the first).
    if (options.animation < 0) {
        scene.animations.clear();
        scene.editor.animation = -1;
    }
    if (options.camera.isEmpty())
        for (auto& [id, node] : scene.nodes)
            node.camera = -1;
    if (options.viewCamera)
        SceneSnapshot::addViewCamera(scene, *options.viewCamera, options.camera.toStdString());
    // Self-contained: the exporter needs nothing but this one file.
    return SceneSnapshot::write(scene, path);
}

void VideoExportJob::onSnapshotWritten()
{
    m_snapshotThread->wait();
    delete m_snapshotThread;
    m_snapshotThread = nullptr;
    if (m_cancelRequested)
        return finish(Outcome::Cancelled, tr("The export was cancelled."));
    if (!m_snapshotError->empty())
        return finish(Outcome::Failed,
                      tr("Could not write the scene for the exporter: %1").arg(QString::fromStdString(*m_snapshotError)));
    launch();
}

void VideoExportJob::launch()
{
    const VideoExportOptions& o = m_options;
    QStringList args{QStringLiteral("video"),
                     m_snapshotDir->filePath(QStringLiteral("scene.glb")),
                     QStringLiteral("-o"),
                     o.imageSequence ? m_stagingDir->path() + QLatin1Char('/')
                                     : m_stagingDir->filePath(QLatin1String(kVideoName)),
                     QStringLiteral("--fps"),
                     QString::number(o.fps),
                     QStringLiteral("--method"),
                     o.method,
                     QStringLiteral("--width"),
                     QString::number(o.width),
                     QStringLiteral("--height"),
                     QString::number(o.height),
                     QStringLiteral("--frames"),
                     QStringLiteral("%1:%2").arg(o.firstFrame).arg(o.endFrame)};
    if (o.animation >= 0)
        args << QStringLiteral("--animation") << QString::number(o.animation);
    if (!o.camera.isEmpty())
        args << QStringLiteral("--camera") << o.camera;
    if (o.method == QLatin1String("pt")) {
        args << QStringLiteral("--spp") << QString::number(o.samples);
        if (o.denoise)
            args << QStringLiteral("--denoise");
    }
    if (!o.imageSequence)
        args << QStringLiteral("--crf") << QString::number(o.crf);
    else if (o.imageFormat == QLatin1String("exr"))
        args << QStringLiteral("--image-format") << o.imageFormat;
    m_arguments = args;

    m_process = new QProcess(this);
    m_process->setStandardOutputFile(QProcess::nullDevice()); // "wrote ...": we say it ourselves
    ChildProcess::prepare(*m_process); // SIGTERM should the editor die: it removes its partial file
    connect(m_process, &QProcess::readyReadStandardError, this, &VideoExportJob::readErrors);
    connect(m_process, &QProcess::finished, this, &VideoExportJob::onProcessFinished);
    connect(m_process, &QProcess::errorOccurred, this, &VideoExportJob::onProcessError);
    m_process->start(program(), args);
}

void VideoExportJob::readErrors()
{
    if (!m_process)
        return;
    m_stderrPending += m_process->readAllStandardError();
    // Progress lines start with '\r' and overwrite each other; other lines end with '\n'.
    for (;;) {
        qsizetype end = -1;
        for (qsizetype i = 0; i < m_stderrPending.size() && end < 0; ++i)
            if (m_stderrPending[i] == '\r' || m_stderrPending[i] == '\n')
                end = i;
        if (end < 0)
            break;
        parseSegment(QString::fromLocal8Bit(m_stderrPending.left(end)), true);
        m_stderrPending.remove(0, end + 1);
    }
    // The latest progress line stays unended until the next frame: read it now.
    parseSegment(QString::fromLocal8Bit(m_stderrPending), false);
}

void VideoExportJob::parseSegment(const QString& segment, bool complete)
{
    static const QRegularExpression pattern(
        QStringLiteral("^frame (\\d+)/(\\d+), ([0-9.]+) s, about ([0-9.]+) s left"));
    const QString text = segment.trimmed();
    const QRegularExpressionMatch m = pattern.match(text);
    if (m.hasMatch()) {
        const int done = m.captured(1).toInt();
        if (done != m_lastDone) {
            m_lastDone = done;
            emit progress(done, m.captured(2).toInt(), m.captured(4).toDouble());
        }
        return;
    }
    if (!complete || text.isEmpty())
        return;
    m_errorLines << text;
    while (m_errorLines.size() > kKeptErrorLines)
        m_errorLines.removeFirst();
}

QString VideoExportJob::errorText() const
{
    QStringList lines;
    for (QString line : m_errorLines) {
        for (const QLatin1String prefix : {QLatin1String("lucent video: "), QLatin1String("error: ")})
            if (line.startsWith(prefix))
                line.remove(0, prefix.size());
        lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

void VideoExportJob::onProcessFinished(int exitCode, QProcess::ExitStatus status)
{
    readErrors();
    parseSegment(QString::fromLocal8Bit(m_stderrPending), true);
    m_stderrPending.clear();
    const QString errors = errorText();
    if (m_cancelRequested)
        return finish(Outcome::Cancelled, tr("The export was cancelled."));
    if (status == QProcess::CrashExit)
        return finish(Outcome::Failed, errors.isEmpty() ? tr("The exporter crashed.")
                                                        : tr("The exporter crashed:\n%1").arg(errors));
    if (exitCode == 130) // SIGTERM or SIGINT from someone else
        return finish(Outcome::Cancelled, tr("The export was cancelled."));
    if (exitCode != 0)
        return finish(Outcome::Failed,
                      errors.isEmpty() ? tr("The exporter stopped with exit code %1.").arg(exitCode) : errors);
    const QString error = commit();
    if (!error.isEmpty())
        return finish(Outcome::Failed, error);
    const QString frames = m_total == 1 ? tr("1 frame") : tr("%1 frames").arg(m_total);
    finish(Outcome::Succeeded, m_options.imageSequence ? tr("Wrote %1 to \"%2\".").arg(frames, m_options.output)
                                                       : tr("Wrote \"%1\" (%2).").arg(m_options.output, frames));
}

void VideoExportJob::onProcessError(QProcess::ProcessError error)
{
    // Crashes come with finished() too; only a start that failed does not.
    if (error == QProcess::FailedToStart)
        finish(Outcome::Failed,
               tr("Could not start the exporter \"%1\": %2").arg(program(), m_process->errorString()));
}

QString VideoExportJob::commit()
{
    if (!m_options.imageSequence)
        return renameReplacing(m_stagingDir->filePath(QLatin1String(kVideoName)), m_options.output);
    const QDir staging(m_stagingDir->path());
    for (const QString& name : staging.entryList(QDir::Files | QDir::Hidden))
        if (QString error = renameReplacing(staging.filePath(name), QDir(m_options.output).filePath(name));
            !error.isEmpty())
            return error;
    return {};
}

void VideoExportJob::finish(Outcome outcome, const QString& message)
{
    if (!m_running)
        return;
    m_running = false;
    m_outcome = outcome;
    m_killTimer.stop();
    if (m_process) {
        m_process->disconnect(this);
        m_process->deleteLater();
        m_process = nullptr;
    }
    m_stagingDir.reset();
    m_snapshotDir.reset();
    if (outcome != Outcome::Succeeded && m_createdOutputFolder)
        QDir().rmdir(m_options.output); // only if empty: nothing of the user's goes
    emit finished(outcome == Outcome::Succeeded, message);
}

void VideoExportJob::failLater(const QString& message)
{
    // Queued, so that start() returns first; dropped if that export ended another way meanwhile.
    QTimer::singleShot(0, this, [this, message, generation = m_generation] {
        if (generation == m_generation)
            finish(Outcome::Failed, message);
    });
}

void VideoExportJob::cancel()
{
    if (!m_running || m_cancelRequested)
        return;
    m_cancelRequested = true;
    // The exporter stops between frames and removes its file; the kill timer covers a frame
    // too long to wait for. Still writing the snapshot: onSnapshotWritten() ends it.
    if (m_process && m_process->state() != QProcess::NotRunning) {
        m_process->terminate();
        m_killTimer.start();
    } else if (!m_snapshotThread) {
        finish(Outcome::Cancelled, tr("The export was cancelled."));
    }
}

} // namespace lucent
