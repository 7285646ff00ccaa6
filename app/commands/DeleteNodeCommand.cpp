#include "DeleteNodeCommand.h"

#include <QCoreApplication>

namespace lucent {

DeleteNodeCommand::DeleteNodeCommand(Document* doc, NodeId id, QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_node(id)
{
    const Node* n = doc->scene().node(id);
    if (!n)
        setObsolete(true);
    setText(QCoreApplication::translate("Commands", "Delete \"%1\"")
                .arg(n ? QString::fromStdString(n->name) : QString()));
}

void DeleteNodeCommand::redo()
{
    if (!m_doc->scene().node(m_node))
        return;
    m_wasSelected = m_doc->selectedNode() == m_node;
    m_removed = m_doc->removeSubtree(m_node, &m_parent, &m_index);
}

void DeleteNodeCommand::undo()
{
    m_doc->insertSubtree(m_removed, m_parent, m_index);
    if (m_wasSelected)
        m_doc->setSelectedNode(m_node);
}

} // namespace lucent
