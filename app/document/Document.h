#pragma once
// The Document: the open scene, its file, its undo stack, the selection and the animation clock.
// Widgets read it and push commands; only commands call the mutators below, so every change is
// undoable and announced through the signals (the RenderSceneBuilder and the views listen).

#include "AnimationEvaluator.h"
#include "Scene.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace lucent {

/// What an edit touched, so the renderer re-uploads only that.
enum ChangeFlag : unsigned {
    ChangeNone = 0,
    ChangeTransforms = 1u << 0,
    ChangeMaterials = 1u << 1,
    ChangeGeometry = 1u << 2,
    ChangeLights = 1u << 3,
    ChangeCameras = 1u << 4,
    ChangeStructure = 1u << 5, ///< nodes added, removed or reparented
    ChangeNames = 1u << 6,
    /// The animation clock or clip changed: pose() is new. View state, not an edit: the scene
    /// is unchanged, nothing is modified, undoable or saved.
    ChangePose = 1u << 7,
    /// Decoded pixels arrived for images (loaded in the background): derived data, not an edit.
    ChangeTextures = 1u << 8,
    ChangeAll = 0xffffffffu,
};
using ChangeFlags = unsigned;

class Document : public QObject
{
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const Scene& scene() const { return m_scene; }
    QUndoStack* undoStack() { return &m_undoStack; }

    /// File the document was opened from or last saved to; empty for an unsaved document.
    QString filePath() const { return m_filePath; }
    void setFilePath(const QString& path);
    /// Unsaved changes: the undo stack is away from its clean state, or markModified() was called.
    bool isModified() const { return m_modifiedWithoutUndo || !m_undoStack.isClean(); }
    /// Marks the current state as saved.
    void markSaved();
    /// The scene differs from its file although no undo step made it so (a restored autosave
    /// replaced it): isModified() stays true, whatever undo and redo do, until the next
    /// markSaved() or reset().
    void markModified();

    /// A file of another format (OBJ, FBX, ...) the scene was imported from; empty for glTF
    /// files and new documents. It names the document but is no save target: filePath() is
    /// empty until the first save.
    QString importedFrom() const { return m_importedFrom; }

    /// Pixels decoded in the background for image `index` (see ImageDecodeQueue). Taken only
    /// while that image still holds `encoded` and has no pixels, so a result for a replaced
    /// scene is dropped. Not an edit: nothing becomes undoable or modified. Emits ChangeTextures.
    bool setImagePixels(int index, const std::shared_ptr<const std::vector<std::uint8_t>>& encoded,
                        std::shared_ptr<const ImagePixels> pixels);

    /// The editor state a save writes into the file (LUCENT_editor). View state, not an edit:
    /// nothing becomes undoable or modified, no signal.
    void setEditorState(const EditorState& state) { m_scene.editor = state; }

    /// Replaces the whole scene (New, Open); clears undo history, selection and animation.
    void reset(Scene scene, const QString& filePath, const QString& importedFrom = QString());

    NodeId selectedNode() const { return m_selected; }
    void setSelectedNode(NodeId id);

    /// Monotonic counter of render-relevant changes; progressive renderers restart when it moves.
    quint64 version() const { return m_version; }

    // ---- animation playback: view state, set directly (no commands), emits ChangePose --------
    /// Index into scene().animations of the clip shown; -1: none (the scene's own transforms).
    int animation() const { return m_animation; }
    /// Out-of-range indices select none.
    void setAnimation(int index);
    /// The clock in seconds; the evaluator clamps it to the clip's keys (looping is the player's).
    double animationTime() const { return m_animationTime; }
    void setAnimationTime(double seconds);
    /// The active clip at the clock's time over the current scene; empty without a clip. Kept
    /// up to date on clip, time and scene changes, so renderers may pass it on every refresh.
    const Pose& pose() const { return m_pose; }

    // ---- mutators: for commands only --------------------------------------------------------
    void setNodeName(NodeId id, const std::string& name);
    void setNodeTransform(NodeId id, const Transform& t);
    NodeSubtree removeSubtree(NodeId id, NodeId* parent, int* index);
    void insertSubtree(const NodeSubtree& subtree, NodeId parent, int index);
    void moveNode(NodeId id, NodeId newParent, int index, const Transform& newLocal);
    void setMaterial(int index, const Material& m);
    /// VXGI's grid settings in the editor state (saved with the file); emits voxelGridChanged.
    void setVoxelGrid(const VoxelGridSettings& grid);
    /// The render settings in the editor state (saved with the file), all but the voxel grid,
    /// which stays setVoxelGrid()'s; emits renderSettingsChanged when something differs.
    void setRenderSettings(const RenderSettings& settings);
    NodeId allocateNodeId() { return m_scene.nextNodeId++; }
    /// Appends to scene().cameras / scene().animations, and takes the last one off again (the
    /// undo of an append: commands undo in order, so what they appended is last).
    void appendCamera(const Camera& camera);
    void removeLastCamera();
    void appendAnimation(const Animation& animation);
    void removeLastAnimation();
    /// Replaces clip `index` (a camera path's keys edited); emits animationEdited, and a pose
    /// change when it is the clip shown.
    void replaceAnimation(int index, const Animation& animation);

signals:
    void sceneReset();
    void nodeChanged(lucent::NodeId id, lucent::ChangeFlags what);
    void structureChanged();
    void materialChanged(int index);
    void selectionChanged(lucent::NodeId id);
    void changed(lucent::ChangeFlags what);
    void filePathChanged(const QString& path);
    /// isModified() changed: follows the undo stack's cleanChanged and markModified().
    void modifiedChanged(bool modified);
    /// setVoxelGrid() changed scene().editor.render.voxels (an undoable edit).
    void voxelGridChanged();
    /// setRenderSettings() changed scene().editor.render (an undoable edit; the viewport and
    /// the View menu and render-settings panel follow it).
    void renderSettingsChanged();
    /// An animation was added or removed (the clip menus list them again).
    void animationsChanged();
    /// Clip `index` was replaced by replaceAnimation (its keys or duration may differ).
    void animationEdited(int index);

private:
    void touch(ChangeFlags what);
    void announceModified();
    void updatePose();

    Scene m_scene;
    QUndoStack m_undoStack;
    QString m_filePath;
    QString m_importedFrom;
    NodeId m_selected = kNoNode;
    quint64 m_version = 0;
    bool m_modifiedWithoutUndo = false;
    bool m_announcedModified = false; ///< isModified() as last sent by modifiedChanged
    int m_animation = -1;
    double m_animationTime = 0.0;
    Pose m_pose;
};

} // namespace lucent
