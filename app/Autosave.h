#pragma once
// Crash insurance for the open document: while it has unsaved changes, a timer writes the scene
// to this editor's recovery slot, so a crash, a kill or a power cut loses at most one interval
// of work. A clean close, a save, New/Open and undoing back to clean delete the slot; a slot
// whose editor is gone is what the next start offers to restore (MainWindow::offerRecovery).
//
// A slot is two files in recoveryDirectory(), named by the owning editor's process id:
//   <pid>.glb   the scene (GltfExporter, atomic)
//   <pid>.json  {"format": 1, "filePath": "<the document's file, or empty>",
//                "savedAt": "<ISO 8601 UTC>", "bootId": "...", "startTime": "..."}
// The .glb is written first, so a slot is never newer than its scene; the sidecar is optional
// for reading (a crash between the two writes of the first autosave loses only the file name).

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

namespace lucent {

class Document;

/// What a recovery slot's sidecar says about it.
struct RecoverySlot
{
    QString scenePath;    ///< the .glb
    QString originalPath; ///< the document's file when it was autosaved; empty: never saved
    QString importedFrom; ///< the OBJ/FBX/... file an unsaved import came from, else empty
    QDateTime savedAt;    ///< when the slot was written (the .glb's time without a sidecar)
    qint64 pid = 0;       ///< the editor that wrote it
};

class Autosave : public QObject
{
    Q_OBJECT
public:
    static constexpr int kDefaultIntervalMs = 60 * 1000;

    explicit Autosave(Document* document, QObject* parent = nullptr);
    /// An orderly shutdown is not a crash: the slot goes with the editor.
    ~Autosave() override;

    /// Time between autosaves while the document is modified (tests use a few milliseconds).
    void setInterval(int milliseconds);
    int interval() const { return m_timer.interval(); }
    /// Whether the timer runs (it does exactly while the document is modified).
    bool isActive() const { return m_timer.isActive(); }

    /// This editor's slot scene file (it exists only after an autosave).
    QString slotPath() const { return m_slotPath; }
    /// Writes the slot now if the document is modified and changed since the last autosave;
    /// returns false only when writing failed (lastError() says why, failed() was emitted).
    bool saveNow();
    /// Deletes this editor's slot (what this object wrote): its changes were saved or given up.
    void discard();
    QString lastError() const { return m_lastError; }

    /// Where all editors of this user keep their slots.
    static QString recoveryDirectory();
    /// Slots left by editors that are no longer running, newest first.
    static QStringList orphanedSlots();
    /// Reads the sidecar of the slot whose scene is `scenePath`.
    static RecoverySlot readSlot(const QString& scenePath);
    /// Deletes a slot: scene, sidecar and temporaries an interrupted write left.
    static void removeSlot(const QString& scenePath);

signals:
    void saved(const QString& scenePath);
    void failed(const QString& message);

private:
    void onModifiedChanged(bool modified);
    void onTimeout();
    bool write();
    /// Whether process `pid` still runs and is the one that wrote the sidecar at `sidecarPath`.
    static bool ownerAlive(qint64 pid, const QString& sidecarPath);

    Document* m_document;
    QTimer m_timer;
    /// A tick while a mouse button is down (a drag) is put off by this one-shot.
    QTimer m_busyRetry;
    QString m_slotPath;
    /// Something changed since the slot was last written. Not Document::version() (a rename
    /// does not move it) nor the undo index (a merged drag or undo-then-edit keeps it).
    bool m_pending = false;
    bool m_written = false; ///< the slot's files are this editor's (written or taken over)
    QString m_lastError;
};

} // namespace lucent
