#pragma once
// One speed-against-accuracy measurement from the editor (#8), run by `lucent bench quality` in a
// child process as VideoExportJob runs `lucent video`: a GL failure or a crash in the bench never
// touches the editor, and the user keeps editing. start() copies the scene, writes the copy as a
// self-contained .glb (SceneSnapshot) with a camera node at the viewport's view on a worker
// thread, then runs the bench on it, looking through that node. The records come back as JSON in
// the same temporary folder, which goes when the job ends however it ends. The child runs a
// little below the editor's priority and gets SIGTERM should the editor die first.

#include "document/Scene.h"
#include "quality/QualityRecord.h"

#include <QObject>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <memory>
#include <optional>
#include <string>
#include <vector>

class QTemporaryDir;
class QThread;

namespace lucent {

struct QualityBenchOptions
{
    bool quick = true;  ///< --quick: few rows, a quick look; else every grid and sample count
    int width = 320;
    int height = 180;
    /// The viewport's view: the snapshot gets a camera node there and the bench looks through
    /// it. Unset: the bench's own choice (the scene's first camera, else a framing of it).
    std::optional<RenderCamera> viewCamera;
    QString sceneName = QStringLiteral("scene"); ///< the snapshot's file name, so the records' scene
    int referenceSpp = 0;  ///< 0: the bench's default
    QString cacheDir;      ///< where references are cached; empty: the bench's default
};

class QualityBenchJob : public QObject
{
    Q_OBJECT
public:
    enum class Outcome { None, Succeeded, Failed, Cancelled };

    explicit QualityBenchJob(QObject* parent = nullptr);
    /// Stops a running bench (SIGTERM, then SIGKILL) and waits for it.
    ~QualityBenchJob() override;

    /// The bench: QCoreApplication::applicationDirPath() + "/lucent" unless set.
    void setProgram(const QString& path) { m_program = path; }
    QString program() const;
    /// How long cancel() waits for the bench to stop before killing it.
    void setKillDelay(int ms) { m_killTimer.setInterval(ms); }

    /// Starts a measurement of a copy of `scene`. False (and nothing starts) while one runs;
    /// every other failure comes through finished(), after start() returned.
    bool start(const Scene& scene, const QualityBenchOptions& options);
    /// Stops the bench; finished(false, ...) follows with outcome() Cancelled.
    void cancel();

    bool isRunning() const { return m_running; }
    Outcome outcome() const { return m_outcome; }
    const QualityBenchOptions& options() const { return m_options; }
    /// The records of the last successful run (empty otherwise).
    const std::vector<QualityRecord>& records() const { return m_records; }
    /// The camera name the bench was pointed at (the view's node), empty when none.
    QString cameraName() const { return m_camera; }
    /// The bench's arguments, for the record and for tests.
    QStringList arguments() const { return m_arguments; }
    /// What the bench printed on stdout (its table: scene, camera, reference, rows).
    QString output() const { return QString::fromLocal8Bit(m_stdout); }
    /// The temporary folder of the running job (snapshot and records); empty when idle.
    QString temporaryPath() const;
    qint64 processId() const { return m_process ? m_process->processId() : 0; }

signals:
    /// `done` of `total` rows measured; `label` names the last ("vxgi grid 128 gpu"), or the
    /// reference before a scene's rows ("reference rendering", "reference cached"). total is 0
    /// until the bench says.
    void progress(int done, int total, const QString& label);
    /// Success: records() holds the rows and `message` says how many. Failure or cancel: why.
    void finished(bool ok, const QString& message);

private:
    void onSnapshotWritten();
    void launch();
    void readErrors();
    void parseLine(const QString& line);
    void onProcessFinished(int exitCode, QProcess::ExitStatus status);
    void onProcessError(QProcess::ProcessError error);
    void finish(Outcome outcome, const QString& message);
    void failLater(const QString& message);
    QString errorText() const;

    QString m_program;
    QualityBenchOptions m_options;
    QString m_camera;
    QStringList m_arguments;
    bool m_running = false;
    unsigned m_generation = 0;
    bool m_cancelRequested = false;
    Outcome m_outcome = Outcome::None;
    std::vector<QualityRecord> m_records;
    std::unique_ptr<QTemporaryDir> m_dir; ///< scene.glb and records.json
    std::shared_ptr<std::string> m_snapshotError;
    QThread* m_snapshotThread = nullptr;
    QProcess* m_process = nullptr;
    QByteArray m_stderrPending;
    QByteArray m_stdout;
    QStringList m_errorLines;
    QTimer m_killTimer;
};

} // namespace lucent
