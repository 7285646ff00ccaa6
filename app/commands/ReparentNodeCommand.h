#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// Moves a node under a new parent (kNoNode: to the roots) at a child index, keeping its world
/// transform as the user sees it. Refuses (isObsolete) a move under its own descendant.
class ReparentNodeCommand : public QUndoCommand
{
public:
    ReparentNodeCommand(Document* doc, NodeId id, NodeId newParent, int index = -1,
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    /// False when the move is impossible (cycle, unknown node); such a command does nothing.
    bool isValid() const { return m_valid; }

private:
    Document* m_doc;
    NodeId m_node;
    NodeId m_oldParent = kNoNode, m_newParent;
    int m_oldIndex = 0, m_newIndex;
    Transform m_oldLocal, m_newLocal;
    bool m_valid = false;
};

} // namespace lucent
