#pragma once
#include "document/CameraTrack.h"
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// Adds a recorded camera path to the scene as glTF has it, so any viewer plays it: a camera, a
/// root node carrying it (placed at the first key) and an animation of that node's translation
/// and rotation sampled from the track. Undo takes all three away again.
class RecordCameraPathCommand : public QUndoCommand
{
public:
    /// `name` names the node, the camera and the animation alike.
    RecordCameraPathCommand(Document* doc, const CameraTrack& track, const std::string& name, float znear, float zfar,
                            QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    NodeId nodeId() const { return m_node.nodes.empty() ? kNoNode : m_node.nodes.front().id; }
    /// The animation's index in scene().animations once done.
    int animationIndex() const { return m_animationIndex; }

private:
    Document* m_doc;
    Camera m_camera;
    NodeSubtree m_node;
    Animation m_animation;
    int m_animationIndex = -1;
};

} // namespace lucent
