#pragma once
// The Document: the open scene, its file, its undo stack and the selection. Widgets read it and
// push commands; only commands call the mutators below, so every change is undoable and
// announced through the signals (the RenderSceneBuilder and the views listen).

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

    /// Replaces the whole scene (New, Open); clears undo history and selection.
    void reset(Scene scene, const QString& filePath);

    NodeId selectedNode() const { return m_selected; }
    void setSelectedNode(NodeId id);

    /// Monotonic counter of render-relevant changes; progressive renderers restart when it moves.
    quint64 version() const { return m_version; }

    // ---- mutators: for commands only --------------------------------------------------------
    void setNodeName(NodeId id, const std::string& name);
    void setNodeTransform(NodeId id, const Transform& t);
    NodeSubtree removeSubtree(NodeId id, NodeId* parent, int* index);
    void insertSubtree(const NodeSubtree& subtree, NodeId parent, int index);
    void moveNode(NodeId id, NodeId newParent, int index, const Transform& newLocal);
    void setMaterial(int index, const Material& m);
    NodeId allocateNodeId() { return m_scene.nextNodeId++; }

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

private:
    void touch(ChangeFlags what);
    void announceModified();

    Scene m_scene;
    QUndoStack m_undoStack;
    QString m_filePath;
    NodeId m_selected = kNoNode;
    quint64 m_version = 0;
    bool m_modifiedWithoutUndo = false;
    bool m_announcedModified = false; ///< isModified() as last sent by modifiedChanged
};

} // namespace lucent
