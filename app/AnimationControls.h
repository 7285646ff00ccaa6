#pragma once
// The Animation menu and the playback clock. The menu holds "No animation" and one checkable
// entry per clip of the open scene (rebuilt on every scene reset), then Play/Pause (P) and
// Rewind (Shift+P). While playing, a ~30 Hz timer advances Document::animationTime() by the real
// time elapsed (QElapsedTimer, so a slow frame does not slow the clip) and loops at the clip's
// duration. Playback is view state: no undo step, the document does not become modified.

#include "document/Document.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <vector>

class QAction;
class QActionGroup;
class QMenu;

namespace lucent {

class AnimationControls : public QObject
{
    Q_OBJECT
public:
    static constexpr int kTickMs = 33;

    /// Fills `menu` (owned by the caller) and keeps it in step with `document`.
    AnimationControls(Document* document, QMenu* menu, QObject* parent = nullptr);

    QAction* playAction() const { return m_play; }
    QAction* rewindAction() const { return m_rewind; }
    /// An action of someone else's listed after Play and Rewind, kept when the menu is rebuilt.
    void addMenuAction(QAction* action);
    bool isPlaying() const { return m_timer.isActive(); }
    /// "<clip>  t = 1.23 / 2.00 s" while a clip is active; empty without one.
    QString statusText() const;
    /// What the menu calls clip `index`: its name, else "Animation <index>" (the index
    /// `lucent render --animation` takes).
    QString clipName(int index) const;

public slots:
    void play();
    void pause();
    void togglePlay();
    void rewind();

signals:
    /// statusText() changed (each tick while playing).
    void statusTextChanged(const QString& text);

private:
    void rebuildMenu();
    std::vector<QAction*> m_extraActions;
    void onDocumentChanged(ChangeFlags what);
    void tick();
    void updateActions();

    Document* m_document;
    QMenu* m_menu;
    QActionGroup* m_clips = nullptr; ///< owns the clip entries; replaced on each rebuild
    QAction* m_play;
    QAction* m_rewind;
    QTimer m_timer;
    QElapsedTimer m_clock; ///< real time since the last tick
};

} // namespace lucent
