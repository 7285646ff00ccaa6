#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

class RenameNodeCommand : public QUndoCommand
{
public:
    RenameNodeCommand(Document* doc, NodeId id, std::string newName, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document* m_doc;
    NodeId m_id;
    std::string m_old, m_new;
};

} // namespace lucent
