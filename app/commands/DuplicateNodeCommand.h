#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// Copies a node and its descendants next to the original (sharing meshes, so a duplicate is an
/// instance). The copies get new ids once, at construction, so redo after undo recreates the
/// very same nodes.
class DuplicateNodeCommand : public QUndoCommand
{
public:
    DuplicateNodeCommand(Document* doc, NodeId id, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    NodeId copyId() const { return m_copy.nodes.empty() ? kNoNode : m_copy.nodes.front().id; }
    /// The nodes this command creates, root first in depth-first order.
    const NodeSubtree& copy() const { return m_copy; }

private:
    Document* m_doc;
    NodeSubtree m_copy;
    NodeId m_parent = kNoNode;
    int m_index = 0;
};

} // namespace lucent
