#pragma once
// The editor window: the Viewport in the centre, Outliner / Inspector / Undo History docks,
// File / Edit / View / Animation menus, unsaved-changes prompts, autosave and crash recovery,
// layout persistence and the status bar.

#include "document/Document.h"

#include <QMainWindow>

class QAction;
class QDockWidget;
class QLabel;
class QProgressBar;
class QMimeData;
class QUndoView;

namespace lucent {

class AnimationControls;
class TimelineDock;
class CameraPathRecorder;
class Autosave;
class ImageDecodeQueue;
class BvhDock;
class ChartsDock;
class InspectorDock;
class OutlinerDock;
class PathTraceDock;
class VoxelGridDock;
class VideoExportController;
class RecentFiles;
class Viewport;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    /// Starts with the built-in default scene and the layout saved by the last session.
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Document* document() const { return m_document; }
    Viewport* viewport() const { return m_viewport; }
    OutlinerDock* outlinerDock() const { return m_outliner; }
    InspectorDock* inspectorDock() const { return m_inspector; }
    QDockWidget* undoDock() const { return m_undoDock; }
    PathTraceDock* pathTraceDock() const { return m_pathTraceDock; }
    BvhDock* bvhDock() const { return m_bvhDock; }
    VoxelGridDock* voxelGridDock() const { return m_voxelGridDock; }
    ChartsDock* chartsDock() const { return m_chartsDock; }
    RecentFiles* recentFiles() const { return m_recent; }
    Autosave* autosave() const { return m_autosave; }
    ImageDecodeQueue* imageDecodeQueue() const { return m_imageQueue; }
    AnimationControls* animationControls() const { return m_animationControls; }
    CameraPathRecorder* cameraRecorder() const { return m_cameraRecorder; }
    TimelineDock* timelineDock() const { return m_timelineDock; }
    VideoExportController* videoExport() const { return m_videoExport; }
    QMenu* animationMenu() const { return m_animationMenu; }
    QAction* undoAction() const { return m_undo; }
    QAction* redoAction() const { return m_redo; }
    QAction* deleteAction() const { return m_delete; }
    QAction* duplicateAction() const { return m_duplicate; }

    /// Interactive (the default): errors and questions are message boxes. Non-interactive (tests,
    /// scripted use): errors are only recorded (lastError(), errorReported()), the
    /// unsaved-changes question is answered "Discard" and Save As, having nobody to ask for a
    /// name, saves nothing.
    void setInteractive(bool interactive) { m_interactive = interactive; }
    bool isInteractive() const { return m_interactive; }
    /// The last error reported to the user; empty when there was none.
    QString lastError() const { return m_lastError; }
    /// File > Optimize with gltfpack: packs the open glTF file into NAME.packed.glb beside it
    /// and opens that. False when not possible or cancelled (lastError() says why).
    bool optimizeWithGltfpack();
    /// What a save writes into LUCENT_editor: the viewport's view, render settings, the clip.
    EditorState editorState();

    /// Asks about unsaved changes, then loads `path` (glTF, or any format Assimp reads: those
    /// are imported, and the first Save asks where to write the glTF). On failure the error is
    /// reported and the open document stays as it was. Returns whether the file is now open.
    bool openFile(const QString& path);
    /// Writes the document to `path` (.gltf or .glb) and makes it the document's file.
    bool saveFile(const QString& path);
    /// Where Save As starts: the document's file; for an imported file the same folder and base
    /// name with .gltf; else "Untitled.gltf" in the last folder used.
    QString suggestedSavePath() const;
    /// For a start: when an editor that is no longer running left unsaved changes, asks whether
    /// to restore the newest (Discard deletes them). Asks nothing when non-interactive. Returns
    /// whether a restore happened.
    bool offerRecovery();
    /// Loads a recovery slot (Autosave::orphanedSlots()) as the document: its original file
    /// name, modified, so Save writes it back there. On failure the error is reported, the
    /// document stays as it was and the slot is kept.
    bool restoreRecovery(const QString& slotPath);
    /// Geometry and dock layout to QSettings (also done on close).
    void saveLayout() const;
    /// Restores what saveLayout() stored; false when nothing was stored.
    bool restoreLayout();

public slots:
    void newDocument();
    void open();
    bool save();
    bool saveAs();
    void resetLayout();

signals:
    void errorReported(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void createStatusBar();
    bool maybeSave();
    bool loadFile(const QString& path);
    /// Offers gltfpack for a freshly opened glTF file that is not packed (once, if installed).
    void offerGltfpack(const QString& path);
    void reportError(const QString& title, const QString& message);
    void updateTitle();
    void updateEditActions();
    void updateNodeCount();
    void deleteSelected();
    void duplicateSelected();
    QString displayName() const;
    /// The first dropped local file that is glTF or a format Assimp reads, or empty.
    static QString sceneFileFromDrop(const QMimeData* mime);

    Document* m_document;
    Viewport* m_viewport;
    OutlinerDock* m_outliner = nullptr;
    InspectorDock* m_inspector = nullptr;
    QDockWidget* m_undoDock = nullptr;
    PathTraceDock* m_pathTraceDock = nullptr;
    BvhDock* m_bvhDock = nullptr;
    VoxelGridDock* m_voxelGridDock = nullptr;
    ChartsDock* m_chartsDock = nullptr;
    QUndoView* m_undoView = nullptr;
    RecentFiles* m_recent = nullptr;
    Autosave* m_autosave = nullptr;
    ImageDecodeQueue* m_imageQueue = nullptr;
    QProgressBar* m_textureProgress = nullptr;
    AnimationControls* m_animationControls = nullptr;
    CameraPathRecorder* m_cameraRecorder = nullptr;
    TimelineDock* m_timelineDock = nullptr;
    VideoExportController* m_videoExport = nullptr;
    QMenu* m_animationMenu = nullptr;

    QAction* m_new = nullptr;
    QAction* m_open = nullptr;
    QAction* m_save = nullptr;
    QAction* m_saveAs = nullptr;
    QAction* m_optimize = nullptr;
    QAction* m_quit = nullptr;
    QAction* m_undo = nullptr;
    QAction* m_redo = nullptr;
    QAction* m_delete = nullptr;
    QAction* m_duplicate = nullptr;
    QAction* m_resetLayout = nullptr;
    QMenu* m_recentMenu = nullptr;

    QLabel* m_frameLabel = nullptr;
    QLabel* m_drawCallLabel = nullptr;
    QLabel* m_triangleLabel = nullptr;
    QLabel* m_nodeLabel = nullptr;
    QLabel* m_animationLabel = nullptr;

    bool m_interactive = true;
    bool m_loading = false;
    QString m_lastError;
};

} // namespace lucent
