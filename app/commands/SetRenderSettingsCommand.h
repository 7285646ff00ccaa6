#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// The render settings a user edits one at a time (the View menu, the render-settings panel);
/// the bits of a mask of them. The voxel grid is SetVoxelGridCommand's.
enum RenderSettingField : unsigned {
    RenderExposure = 1u << 0,
    RenderTonemapper = 1u << 1,
    RenderShadows = 1u << 2,
    RenderShadowMapSize = 1u << 3,
    RenderRayTracedShadows = 1u << 4,
    RenderVxgi = 1u << 5,
    RenderConeTraceScale = 1u << 6,
    RenderConeTemporalFrames = 1u << 7,
    RenderBloom = 1u << 8,
    RenderBloomThreshold = 1u << 9,
    RenderBloomStrength = 1u << 10,
    RenderSsao = 1u << 11,
    RenderSsaoRadius = 1u << 12,
    RenderSsaoIntensity = 1u << 13,
    RenderFrustumCulling = 1u << 14,
    RenderHighlightSelection = 1u << 15,
    RenderTaa = 1u << 16,
    RenderScale = 1u << 17,
    RenderSsr = 1u << 18,
    RenderSsrMaxDistance = 1u << 19,
    RenderSsrMaxRoughness = 1u << 20,
    RenderAtmosphere = 1u << 21,
    RenderVolumetric = 1u << 22,
    RenderFogDensity = 1u << 23,
    RenderFogAnisotropy = 1u << 24,
    RenderOit = 1u << 25,
    RenderOcclusionCulling = 1u << 26,
    RenderMultiDrawIndirect = 1u << 27,
    RenderSsrHierarchical = 1u << 28,
};

/// Replaces the document's render settings (all but the voxel grid), so that they are undoable
/// and saved with the file. Edits of the same fields within one interaction (one spin-box
/// session) merge into one undo step; an edit of another field, or a new interaction, does not.
class SetRenderSettingsCommand : public QUndoCommand
{
public:
    SetRenderSettingsCommand(Document* doc, const RenderSettings& settings, int interaction = 0,
                             QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

    /// The RenderSettingField bits where `a` and `b` differ.
    static unsigned changedFields(const RenderSettings& a, const RenderSettings& b);

private:
    Document* m_doc;
    RenderSettings m_old, m_new;
    unsigned m_fields; ///< changedFields(m_old, m_new) as pushed: what this command is about
    int m_interaction;
};

} // namespace lucent
