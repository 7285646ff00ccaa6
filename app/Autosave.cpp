#include "Autosave.h"

#include "document/Document.h"
#include "io/AtomicFile.h"
#include "io/GltfExporter.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <algorithm>
#include <cerrno>
#include <signal.h>

namespace lucent {

namespace {
constexpr int kFormat = 1;
// A tick during a drag waits this long for the button to come up: writing a large scene stalls
// the UI thread, and a hitch mid-drag is worse than a second's delay.
constexpr int kBusyRetryMs = 1000;

QString sidecarFor(const QString& scenePath)
{
    return scenePath.left(scenePath.size() - int(qstrlen(".glb"))) + QStringLiteral(".json");
}

QString readFirstLine(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromLatin1(f.readLine()).trimmed();
}

/// Changes with every boot: a slot from before a reboot is orphaned whatever its pid is now.
QString bootId()
{
    return readFirstLine(QStringLiteral("/proc/sys/kernel/random/boot_id"));
}

/// The process's start time in clock ticks since boot (field 22 of /proc/<pid>/stat), which
/// tells a reused pid from the editor that wrote the slot. Empty when unavailable.
QString processStartTime(qint64 pid)
{
    const QString stat = readFirstLine(QStringLiteral("/proc/%1/stat").arg(pid));
    // The command name (field 2) is in parentheses and may hold spaces: count after the last ')'.
    const qsizetype close = stat.lastIndexOf(QLatin1Char(')'));
    if (close < 0)
        return {};
    const QStringList fields = stat.mid(close + 1).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    constexpr int kStartTimeAfterName = 22 - 3; // fields[0] is field 3 (state)
    return fields.size() > kStartTimeAfterName ? fields.at(kStartTimeAfterName) : QString();
}

bool processExists(qint64 pid)
{
    if (pid <= 0)
        return false;
    // EPERM: it exists but belongs to someone else. Recovery folders are per user, so that is a
    // reused pid, which the start time comparison in ownerAlive() tells apart.
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

QJsonObject readSidecar(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}
} // namespace

Autosave::Autosave(Document* document, QObject* parent)
    : QObject(parent), m_document(document),
      m_slotPath(QDir(recoveryDirectory())
                     .filePath(QString::number(QCoreApplication::applicationPid()) +
                               QStringLiteral(".glb")))
{
    m_timer.setInterval(kDefaultIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::onTimeout);
    m_busyRetry.setSingleShot(true);
    m_busyRetry.setInterval(kBusyRetryMs);
    connect(&m_busyRetry, &QTimer::timeout, this, [this] {
        if (m_timer.isActive())
            onTimeout();
    });
    connect(m_document, &Document::modifiedChanged, this, &Autosave::onModifiedChanged);
    // Every mutation emits changed(), names included; sceneReset comes with one too. Playback
    // (ChangePose) changes no saved data: a slot written before it is still current.
    connect(m_document, &Document::changed, this, [this](ChangeFlags what) {
        if (what & ~ChangePose)
            m_pending = true;
    });
    // Render settings and the voxel grid are saved data too, edited without changed().
    connect(m_document, &Document::renderSettingsChanged, this, [this] { m_pending = true; });
    connect(m_document, &Document::voxelGridChanged, this, [this] { m_pending = true; });
    if (m_document->isModified())
        onModifiedChanged(true);
}

Autosave::~Autosave()
{
    // An orderly shutdown is not a crash. Not discard(): the Document, a sibling in the window,
    // may already be gone.
    if (m_written)
        removeSlot(m_slotPath);
}

void Autosave::setInterval(int milliseconds)
{
    m_timer.setInterval(std::max(1, milliseconds));
}

void Autosave::onModifiedChanged(bool modified)
{
    if (modified) {
        m_pending = true;
        if (!m_timer.isActive())
            m_timer.start();
    } else {
        // Saved, reset to a new or opened document, or undone back to clean: nothing to rescue.
        m_timer.stop();
        m_busyRetry.stop();
        discard();
    }
}

void Autosave::onTimeout()
{
    if (QGuiApplication::mouseButtons() != Qt::NoButton) {
        m_busyRetry.start();
        return;
    }
    saveNow();
}

bool Autosave::saveNow()
{
    if (!m_document->isModified() || !m_pending)
        return true;
    if (!write()) {
        // Keep m_pending: the next tick tries again (the disk may have room by then).
        emit failed(m_lastError);
        return false;
    }
    m_pending = false;
    m_lastError.clear();
    emit saved(m_slotPath);
    return true;
}

bool Autosave::write()
{
    const QString dir = recoveryDirectory();
    if (!QDir().mkpath(dir)) {
        m_lastError = tr("Cannot create the recovery folder \"%1\".").arg(QDir::toNativeSeparators(dir));
        return false;
    }
    std::string error =
        GltfExporter::save(m_document->scene(), QFile::encodeName(m_slotPath).toStdString());
    if (error.empty()) {
        // Whatever was under our name is replaced by our scene now: the slot is ours to delete.
        m_written = true;
        QJsonObject meta;
        meta.insert(QStringLiteral("format"), kFormat);
        meta.insert(QStringLiteral("filePath"), m_document->filePath());
        meta.insert(QStringLiteral("importedFrom"), m_document->importedFrom());
        meta.insert(QStringLiteral("savedAt"),
                    QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
        meta.insert(QStringLiteral("bootId"), bootId());
        meta.insert(QStringLiteral("startTime"),
                    processStartTime(QCoreApplication::applicationPid()));
        const QByteArray json = QJsonDocument(meta).toJson();
        error = writeFileAtomically(QFile::encodeName(sidecarFor(m_slotPath)).toStdString(),
                                    std::string_view(json.constData(), std::size_t(json.size())));
    }
    if (!error.empty()) {
        m_lastError = tr("Autosave failed: %1").arg(QString::fromStdString(error));
        return false;
    }
    return true;
}

void Autosave::discard()
{
    // Only what this editor wrote. Files under our name that we did not write were left by an
    // earlier process with the same pid (before a reboot): an orphan for offerRecovery.
    if (m_written)
        removeSlot(m_slotPath);
    m_written = false;
    // Whatever is still unsaved is in no slot now.
    m_pending = m_document->isModified();
}

QString Autosave::recoveryDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
           QStringLiteral("/recovery");
}

RecoverySlot Autosave::readSlot(const QString& scenePath)
{
    RecoverySlot slot;
    slot.scenePath = scenePath;
    slot.pid = QFileInfo(scenePath).completeBaseName().toLongLong();
    const QJsonObject meta = readSidecar(sidecarFor(scenePath));
    slot.originalPath = meta.value(QStringLiteral("filePath")).toString();
    slot.importedFrom = meta.value(QStringLiteral("importedFrom")).toString();
    slot.savedAt = QDateTime::fromString(meta.value(QStringLiteral("savedAt")).toString(),
                                         Qt::ISODateWithMs);
    if (!slot.savedAt.isValid())
        slot.savedAt = QFileInfo(scenePath).lastModified();
    return slot;
}

bool Autosave::ownerAlive(qint64 pid, const QString& sidecarPath)
{
    if (!processExists(pid))
        return false;
    // The pid is taken, but maybe by another process than the writer: compare what the writer
    // recorded about itself, where it did.
    const QJsonObject meta = readSidecar(sidecarPath);
    const QString boot = meta.value(QStringLiteral("bootId")).toString();
    if (!boot.isEmpty() && boot != bootId())
        return false;
    const QString start = meta.value(QStringLiteral("startTime")).toString();
    return start.isEmpty() || start == processStartTime(pid);
}

QStringList Autosave::orphanedSlots()
{
    const QDir dir(recoveryDirectory());
    std::vector<RecoverySlot> found;
    for (const QFileInfo& file : dir.entryInfoList({QStringLiteral("*.glb")}, QDir::Files)) {
        // Only "<pid>.glb" is a slot; the temporaries of an interrupted write start with '.'.
        bool isNumber = false;
        const qint64 pid = file.completeBaseName().toLongLong(&isNumber);
        if (!isNumber || pid <= 0)
            continue;
        if (ownerAlive(pid, sidecarFor(file.filePath())))
            continue;
        found.push_back(readSlot(file.filePath()));
    }
    std::stable_sort(found.begin(), found.end(), [](const RecoverySlot& a, const RecoverySlot& b) {
        return a.savedAt > b.savedAt;
    });
    QStringList paths;
    for (const RecoverySlot& slot : found)
        paths.append(slot.scenePath);
    return paths;
}

void Autosave::removeSlot(const QString& scenePath)
{
    const QFileInfo scene(scenePath);
    const QString sidecar = sidecarFor(scenePath);
    QFile::remove(scenePath);
    QFile::remove(sidecar);
    // writeFileAtomically names its temporaries ".<name>.XXXXXX"; a crash mid-write leaves one.
    QDir dir = scene.dir();
    const QStringList temporaries =
        dir.entryList({QLatin1Char('.') + scene.fileName() + QStringLiteral(".*"),
                       QLatin1Char('.') + QFileInfo(sidecar).fileName() + QStringLiteral(".*")},
                      QDir::Files | QDir::Hidden);
    for (const QString& name : temporaries)
        dir.remove(name);
}

} // namespace lucent
