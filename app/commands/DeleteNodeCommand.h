#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// Deletes a node and its descendants; undo puts the subtree back where it was, same ids.
class DeleteNodeCommand : public QUndoCommand
{
public:
    DeleteNodeCommand(Document* doc, NodeId id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_doc;
    NodeId m_node;
    NodeSubtree m_removed;
    NodeId m_parent = kNoNode;
    int m_index = 0;
    bool m_wasSelected = false;
};

} // namespace lucent
