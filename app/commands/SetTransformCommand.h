#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// Sets a node's local transform. Commands of one interaction (a gizmo drag, press to release)
/// merge, so the whole drag is one undo step that returns to the transform before the press.
class SetTransformCommand : public QUndoCommand
{
public:
    SetTransformCommand(Document* doc, NodeId id, const Transform& t, int interaction = 0,
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_doc;
    NodeId m_node;
    Transform m_old, m_new;
    int m_interaction;
};

} // namespace lucent
