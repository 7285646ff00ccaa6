#include "SetVoxelGridCommand.h"

#include "CommandIds.h"

#include <QCoreApplication>

namespace lucent {

SetVoxelGridCommand::SetVoxelGridCommand(Document* doc, const VoxelGridSettings& grid, int interaction, QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_old(doc->scene().editor.render.voxels), m_new(grid), m_interaction(interaction)
{
    setText(QCoreApplication::translate("Commands", "Change voxel grid"));
}

void SetVoxelGridCommand::redo() { m_doc->setVoxelGrid(m_new); }
void SetVoxelGridCommand::undo() { m_doc->setVoxelGrid(m_old); }

int SetVoxelGridCommand::id() const { return m_interaction != 0 ? kSetVoxelGridCommandId : -1; }

bool SetVoxelGridCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const SetVoxelGridCommand*>(other);
    if (!o || o->m_interaction != m_interaction)
        return false;
    m_new = o->m_new;
    return true;
}

} // namespace lucent
