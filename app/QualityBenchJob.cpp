#include "QualityBenchJob.h"

#include "ChildProcess.h"

#include "SceneSnapshot.h"
#include "quality/QualityJson.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>

namespace lucent {

namespace {
constexpr int kKeptErrorLines = 20;
const QLatin1String kRecordsName("records.json");

/// The snapshot's file name: the document's name as the records' scene, without characters a
/// file name cannot hold.
QString snapshotName(const QString& sceneName)
{
    QString base = QFileInfo(sceneName).completeBaseName();
    base.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._ -]")), QStringLiteral("_"));
    if (base.isEmpty() || base.startsWith(QLatin1Char('.')))
        base.prepend(QStringLiteral("scene"));
    return base + QStringLiteral(".glb");
}
} // namespace

QualityBenchJob::QualityBenchJob(QObject* parent) : QObject(parent)
{
    // The bench has no SIGTERM handler: the signal ends it at once, mid-row. The kill covers a
    // bench stuck in a driver call that does not return to take it.
    m_killTimer.setSingleShot(true);
    m_killTimer.setInterval(3000);
    connect(&m_killTimer, &QTimer::timeout, this, [this] {
        if (m_process && m_process->state() != QProcess::NotRunning)
            m_process->kill();
    });
}

QualityBenchJob::~QualityBenchJob()
{
    // The editor is closing: stop the bench rather than leave it measuring for nobody.
    ChildProcess::stop(m_process, this);
    if (m_snapshotThread) {
        m_snapshotThread->wait();
        delete m_snapshotThread;
    }
}

QString QualityBenchJob::program() const
{
    return m_program.isEmpty() ? QCoreApplication::applicationDirPath() + QStringLiteral("/lucent") : m_program;
}

QString QualityBenchJob::temporaryPath() const { return m_dir ? m_dir->path() : QString(); }

bool QualityBenchJob::start(const Scene& scene, const QualityBenchOptions& options)
{
    if (m_running)
        return false;
    m_running = true;
    ++m_generation;
    m_cancelRequested = false;
    m_outcome = Outcome::None;
    m_options = options;
    m_records.clear();
    m_errorLines.clear();
    m_stderrPending.clear();
    m_stdout.clear();
    m_arguments.clear();
    m_camera.clear();

    // The bench's own limits, said here in words rather than as its usage text.
    if (options.width < 11 || options.height < 11 || options.width > 8192 || options.height > 8192) {
        failLater(tr("The image size %1x%2 is out of range (11 to 8192 pixels a side).")
                      .arg(options.width)
                      .arg(options.height));
        return true;
    }
    m_dir = std::make_unique<QTemporaryDir>();
    if (!m_dir->isValid()) {
        failLater(tr("Cannot make a temporary folder: %1").arg(m_dir->errorString()));
        return true;
    }

    // The copy: edits after this moment are not measured. The bench renders the scene at rest,
    // so the clips stay out (a smaller file, and the reference cached under its bytes survives
    // an edit of a clip).
    auto snapshot = std::make_shared<Scene>(scene);
    snapshot->animations.clear();
    snapshot->editor.animation = -1;
    if (options.viewCamera) {
        const std::string name = SceneSnapshot::freeCameraName(*snapshot);
        m_camera = QString::fromStdString(name);
        SceneSnapshot::addViewCamera(*snapshot, *options.viewCamera, name);
    }
    const std::string path = QFile::encodeName(m_dir->filePath(snapshotName(options.sceneName))).toStdString();
    m_snapshotError = std::make_shared<std::string>();
    m_snapshotThread = QThread::create([snapshot, path, error = m_snapshotError] {
        *error = SceneSnapshot::write(*snapshot, path);
    });
    connect(m_snapshotThread, &QThread::finished, this, &QualityBenchJob::onSnapshotWritten);
    m_snapshotThread->start();
    emit progress(0, 0, tr("writing the scene"));
    return true;
}

void QualityBenchJob::onSnapshotWritten()
{
    m_snapshotThread->wait();
    delete m_snapshotThread;
    m_snapshotThread = nullptr;
    if (m_cancelRequested)
        return finish(Outcome::Cancelled, tr("The measurement was cancelled."));
    if (!m_snapshotError->empty())
        return finish(Outcome::Failed, tr("Could not write the scene for the bench: %1")
                                           .arg(QString::fromStdString(*m_snapshotError)));
    launch();
}

void QualityBenchJob::launch()
{
    const QualityBenchOptions& o = m_options;
    QStringList args{QStringLiteral("bench"),
                     QStringLiteral("quality"),
                     m_dir->filePath(snapshotName(o.sceneName)),
                     QStringLiteral("--json"),
                     m_dir->filePath(kRecordsName),
                     QStringLiteral("--width"),
                     QString::number(o.width),
                     QStringLiteral("--height"),
                     QString::number(o.height)};
    if (!m_camera.isEmpty())
        args << QStringLiteral("--camera") << m_camera;
    if (o.quick)
        args << QStringLiteral("--quick");
    if (o.referenceSpp > 0)
        args << QStringLiteral("--reference-spp") << QString::number(o.referenceSpp);
    if (!o.cacheDir.isEmpty())
        args << QStringLiteral("--cache") << o.cacheDir;
    m_arguments = args;

    m_process = new QProcess(this);
    ChildProcess::prepare(*m_process);
    connect(m_process, &QProcess::readyReadStandardError, this, &QualityBenchJob::readErrors);
    connect(m_process, &QProcess::readyReadStandardOutput, this,
            [this] { m_stdout += m_process->readAllStandardOutput(); });
    connect(m_process, &QProcess::finished, this, &QualityBenchJob::onProcessFinished);
    connect(m_process, &QProcess::errorOccurred, this, &QualityBenchJob::onProcessError);
    m_process->start(program(), args);
}

void QualityBenchJob::readErrors()
{
    if (!m_process)
        return;
    m_stderrPending += m_process->readAllStandardError();
    for (qsizetype end; (end = m_stderrPending.indexOf('\n')) >= 0;) {
        parseLine(QString::fromLocal8Bit(m_stderrPending.left(end)));
        m_stderrPending.remove(0, end + 1);
    }
}

void QualityBenchJob::parseLine(const QString& line)
{
    static const QRegularExpression pattern(QStringLiteral("^progress (\\d+)/(\\d+) (.+)$"));
    const QString text = line.trimmed();
    if (text.isEmpty())
        return;
    const QRegularExpressionMatch m = pattern.match(text);
    if (m.hasMatch()) {
        emit progress(m.captured(1).toInt(), m.captured(2).toInt(), m.captured(3));
        return;
    }
    m_errorLines << text;
    while (m_errorLines.size() > kKeptErrorLines)
        m_errorLines.removeFirst();
}

QString QualityBenchJob::errorText() const
{
    // The bench's own words, less its name and the usage text that follows a usage error.
    QStringList lines;
    for (QString line : m_errorLines) {
        if (line.startsWith(QLatin1String("usage:")) || line.startsWith(QLatin1String("  ")))
            continue;
        for (const QLatin1String prefix : {QLatin1String("lucent bench quality: "), QLatin1String("error: ")})
            if (line.startsWith(prefix))
                line.remove(0, prefix.size());
        lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

void QualityBenchJob::onProcessFinished(int exitCode, QProcess::ExitStatus status)
{
    readErrors();
    parseLine(QString::fromLocal8Bit(m_stderrPending));
    m_stderrPending.clear();
    m_stdout += m_process->readAllStandardOutput();
    const QString errors = errorText();
    if (m_cancelRequested)
        return finish(Outcome::Cancelled, tr("The measurement was cancelled."));
    if (status == QProcess::CrashExit)
        return finish(Outcome::Failed, errors.isEmpty() ? tr("The bench crashed.")
                                                        : tr("The bench crashed:\n%1").arg(errors));
    if (exitCode != 0)
        return finish(Outcome::Failed,
                      errors.isEmpty() ? tr("The bench stopped with exit code %1.").arg(exitCode) : errors);
    std::vector<QualityRecord> records;
    std::string error;
    if (!QualityJson::read(QFile::encodeName(m_dir->filePath(kRecordsName)).toStdString(), &records, &error))
        return finish(Outcome::Failed, tr("The bench's records could not be read: %1").arg(QString::fromStdString(error)));
    if (records.empty())
        return finish(Outcome::Failed, tr("The bench measured nothing."));
    m_records = std::move(records);
    const int rows = int(m_records.size());
    finish(Outcome::Succeeded, rows == 1 ? tr("Measured 1 row.") : tr("Measured %1 rows.").arg(rows));
}

void QualityBenchJob::onProcessError(QProcess::ProcessError error)
{
    // Crashes come with finished() too; only a start that failed does not.
    if (error == QProcess::FailedToStart)
        finish(Outcome::Failed, tr("Could not start the bench \"%1\": %2").arg(program(), m_process->errorString()));
}

void QualityBenchJob::finish(Outcome outcome, const QString& message)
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
    m_dir.reset();
    emit finished(outcome == Outcome::Succeeded, message);
}

void QualityBenchJob::failLater(const QString& message)
{
    // Queued, so that start() returns first; dropped if that job ended another way meanwhile.
    QTimer::singleShot(0, this, [this, message, generation = m_generation] {
        if (generation == m_generation)
            finish(Outcome::Failed, message);
    });
}

void QualityBenchJob::cancel()
{
    if (!m_running || m_cancelRequested)
        return;
    m_cancelRequested = true;
    // Still writing the snapshot: onSnapshotWritten() ends it.
    if (m_process && m_process->state() != QProcess::NotRunning) {
        m_process->terminate();
        m_killTimer.start();
    } else if (!m_snapshotThread) {
        finish(Outcome::Cancelled, tr("The measurement was cancelled."));
    }
}

} // namespace lucent
