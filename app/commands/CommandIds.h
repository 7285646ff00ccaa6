#pragma once
// QUndoCommand::id() values: commands with the same id may merge within one interaction.
namespace lucent {
enum CommandId : int {
    kSetTransformCommandId = 1,
    kSetMaterialCommandId = 2,
    kSetVoxelGridCommandId = 3,
    kEditCameraTrackCommandId = 4,
    kSetRenderSettingsCommandId = 5,
};
/// A new number for each press-to-release interaction (one gizmo drag, one spin box edit), so
/// commands merge within it and never across two of them.
int nextInteractionId();
} // namespace lucent
