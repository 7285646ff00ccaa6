#include "RenameNodeCommand.h"

#include <QCoreApplication>

namespace lucent {

RenameNodeCommand::RenameNodeCommand(Document* doc, NodeId id, std::string newName, QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_id(id), m_new(std::move(newName))
{
    const Node* n = doc->scene().node(id);
    m_old = n ? n->name : std::string();
    setText(QCoreApplication::translate("Commands", "Rename \"%1\" to \"%2\"")
                .arg(QString::fromStdString(m_old), QString::fromStdString(m_new)));
}

void RenameNodeCommand::redo() { m_doc->setNodeName(m_id, m_new); }
void RenameNodeCommand::undo() { m_doc->setNodeName(m_id, m_old); }

} // namespace lucent
