#include "DuplicateNodeCommand.h"

#include <QCoreApplication>

#include <algorithm>
#include <map>

namespace lucent {

DuplicateNodeCommand::DuplicateNodeCommand(Document* doc, NodeId id, QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc)
{
    const Scene& s = doc->scene();
    const Node* n = s.node(id);
    if (!n) {
        setObsolete(true);
        return;
    }
    m_copy = s.extractSubtree(id);
    std::map<NodeId, NodeId> remap;
    for (Node& c : m_copy.nodes)
        remap[c.id] = doc->allocateNodeId();
    for (Node& c : m_copy.nodes) {
        c.id = remap[c.id];
        if (auto it = remap.find(c.parent); it != remap.end())
            c.parent = it->second;
        for (NodeId& child : c.children)
            child = remap[child];
    }
    m_copy.nodes.front().name =
        QCoreApplication::translate("Commands", "%1 (copy)").arg(QString::fromStdString(n->name)).toStdString();
    m_parent = n->parent;
    const auto& sib = s.siblings(id);
    m_index = int(std::find(sib.begin(), sib.end(), id) - sib.begin()) + 1;
    setText(QCoreApplication::translate("Commands", "Duplicate \"%1\"").arg(QString::fromStdString(n->name)));
}

void DuplicateNodeCommand::redo()
{
    m_doc->insertSubtree(m_copy, m_parent, m_index);
    m_doc->setSelectedNode(copyId());
}

void DuplicateNodeCommand::undo()
{
    m_doc->removeSubtree(copyId(), nullptr, nullptr);
}

} // namespace lucent
