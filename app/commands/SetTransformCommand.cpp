#include "SetTransformCommand.h"

#include "CommandIds.h"

#include <QCoreApplication>

namespace lucent {

SetTransformCommand::SetTransformCommand(Document* doc, NodeId id, const Transform& t,
                                         int interaction, QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_node(id), m_new(t), m_interaction(interaction)
{
    const Node* n = doc->scene().node(id);
    m_old = n ? n->transform : Transform{};
    setText(QCoreApplication::translate("Commands", "Transform \"%1\"")
                .arg(n ? QString::fromStdString(n->name) : QString()));
}

void SetTransformCommand::redo() { m_doc->setNodeTransform(m_node, m_new); }
void SetTransformCommand::undo() { m_doc->setNodeTransform(m_node, m_old); }

int SetTransformCommand::id() const
{
    // Interaction 0 means "a single edit": never merge.
    return m_interaction ? kSetTransformCommandId : -1;
}

bool SetTransformCommand::mergeWith(const QUndoCommand* other)
{
    auto* o = static_cast<const SetTransformCommand*>(other);
    if (o->m_node != m_node || o->m_interaction != m_interaction)
        return false;
    m_new = o->m_new;
    return true;
}

} // namespace lucent
