#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// Changes VXGI's voxel grid (bounds, resolution, mips, bounces) in the document's editor state,
/// so that it is undoable and saved with the file. Edits within one interaction (one spin-box
/// drag) merge into one undo step.
class SetVoxelGridCommand : public QUndoCommand
{
public:
    SetVoxelGridCommand(Document* doc, const VoxelGridSettings& grid, int interaction = 0, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_doc;
    VoxelGridSettings m_old, m_new;
    int m_interaction;
};

} // namespace lucent
