#include "SetRenderSettingsCommand.h"

#include "CommandIds.h"

#include <QCoreApplication>

namespace lucent {

namespace {
/// The undo history's name of an edit of one field; several at once are "render settings".
const char* editName(unsigned fields)
{
    switch (fields) {
    case RenderExposure: return QT_TRANSLATE_NOOP("Commands", "Change exposure");
    case RenderTonemapper: return QT_TRANSLATE_NOOP("Commands", "Change tonemapper");
    case RenderShadows: return QT_TRANSLATE_NOOP("Commands", "Switch shadows");
    case RenderShadowMapSize: return QT_TRANSLATE_NOOP("Commands", "Change shadow map size");
    case RenderRayTracedShadows: return QT_TRANSLATE_NOOP("Commands", "Switch ray-traced shadows");
    case RenderVxgi: return QT_TRANSLATE_NOOP("Commands", "Switch global illumination");
    case RenderConeTraceScale: return QT_TRANSLATE_NOOP("Commands", "Change cone trace scale");
    case RenderConeTemporalFrames: return QT_TRANSLATE_NOOP("Commands", "Change temporal frames");
    case RenderBloom: return QT_TRANSLATE_NOOP("Commands", "Switch bloom");
    case RenderBloomThreshold: return QT_TRANSLATE_NOOP("Commands", "Change bloom threshold");
    case RenderBloomStrength: return QT_TRANSLATE_NOOP("Commands", "Change bloom strength");
    case RenderSsao: return QT_TRANSLATE_NOOP("Commands", "Switch ambient occlusion");
    case RenderSsaoRadius: return QT_TRANSLATE_NOOP("Commands", "Change ambient occlusion radius");
    case RenderSsaoIntensity: return QT_TRANSLATE_NOOP("Commands", "Change ambient occlusion intensity");
    case RenderFrustumCulling: return QT_TRANSLATE_NOOP("Commands", "Switch frustum culling");
    case RenderHighlightSelection: return QT_TRANSLATE_NOOP("Commands", "Switch selection highlight");
    case RenderTaa: return QT_TRANSLATE_NOOP("Commands", "Switch temporal anti-aliasing");
    case RenderScale: return QT_TRANSLATE_NOOP("Commands", "Change render scale");
    case RenderSsr: return QT_TRANSLATE_NOOP("Commands", "Switch reflections");
    case RenderSsrMaxDistance: return QT_TRANSLATE_NOOP("Commands", "Change reflection distance");
    case RenderSsrMaxRoughness: return QT_TRANSLATE_NOOP("Commands", "Change reflection roughness limit");
    case RenderAtmosphere: return QT_TRANSLATE_NOOP("Commands", "Switch atmosphere");
    case RenderVolumetric: return QT_TRANSLATE_NOOP("Commands", "Switch volumetric light");
    case RenderFogDensity: return QT_TRANSLATE_NOOP("Commands", "Change fog density");
    case RenderFogAnisotropy: return QT_TRANSLATE_NOOP("Commands", "Change fog anisotropy");
    case RenderOit: return QT_TRANSLATE_NOOP("Commands", "Switch order-independent transparency");
    case RenderOcclusionCulling: return QT_TRANSLATE_NOOP("Commands", "Switch occlusion culling");
    case RenderMultiDrawIndirect: return QT_TRANSLATE_NOOP("Commands", "Switch multi-draw indirect");
    case RenderSsrHierarchical: return QT_TRANSLATE_NOOP("Commands", "Switch hierarchical reflection march");
    default: return QT_TRANSLATE_NOOP("Commands", "Change render settings");
    }
}
} // namespace

SetRenderSettingsCommand::SetRenderSettingsCommand(Document* doc, const RenderSettings& settings, int interaction,
                                                   QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_old(doc->scene().editor.render), m_new(settings),
      m_interaction(interaction)
{
    m_new.voxels = m_old.voxels; // never this command's to change (see Document::setRenderSettings)
    m_fields = changedFields(m_old, m_new);
    setObsolete(m_fields == 0); // nothing changes: the stack takes no step
    setText(QCoreApplication::translate("Commands", editName(m_fields)));
}

unsigned SetRenderSettingsCommand::changedFields(const RenderSettings& a, const RenderSettings& b)
{
    unsigned f = 0;
    auto mark = [&f](bool differs, RenderSettingField field) {
        if (differs)
            f |= field;
    };
    mark(a.exposure != b.exposure, RenderExposure);
    mark(a.tonemapper != b.tonemapper, RenderTonemapper);
    mark(a.shadows != b.shadows, RenderShadows);
    mark(a.shadowMapSize != b.shadowMapSize, RenderShadowMapSize);
    mark(a.rayTracedShadows != b.rayTracedShadows, RenderRayTracedShadows);
    mark(a.vxgi != b.vxgi, RenderVxgi);
    mark(a.coneTraceScale != b.coneTraceScale, RenderConeTraceScale);
    mark(a.coneTemporalFrames != b.coneTemporalFrames, RenderConeTemporalFrames);
    mark(a.bloom != b.bloom, RenderBloom);
    mark(a.bloomThreshold != b.bloomThreshold, RenderBloomThreshold);
    mark(a.bloomStrength != b.bloomStrength, RenderBloomStrength);
    mark(a.ssao != b.ssao, RenderSsao);
    mark(a.ssaoRadius != b.ssaoRadius, RenderSsaoRadius);
    mark(a.ssaoIntensity != b.ssaoIntensity, RenderSsaoIntensity);
    mark(a.frustumCulling != b.frustumCulling, RenderFrustumCulling);
    mark(a.highlightSelection != b.highlightSelection, RenderHighlightSelection);
    mark(a.taa != b.taa, RenderTaa);
    mark(a.renderScale != b.renderScale, RenderScale);
    mark(a.ssr != b.ssr, RenderSsr);
    mark(a.ssrMaxDistance != b.ssrMaxDistance, RenderSsrMaxDistance);
    mark(a.ssrMaxRoughness != b.ssrMaxRoughness, RenderSsrMaxRoughness);
    mark(a.atmosphere != b.atmosphere, RenderAtmosphere);
    mark(a.volumetric != b.volumetric, RenderVolumetric);
    mark(a.fogDensity != b.fogDensity, RenderFogDensity);
    mark(a.fogAnisotropy != b.fogAnisotropy, RenderFogAnisotropy);
    mark(a.oit != b.oit, RenderOit);
    mark(a.occlusionCulling != b.occlusionCulling, RenderOcclusionCulling);
    mark(a.multiDrawIndirect != b.multiDrawIndirect, RenderMultiDrawIndirect);
    mark(a.ssrHierarchical != b.ssrHierarchical, RenderSsrHierarchical);
    return f;
}

void SetRenderSettingsCommand::redo() { m_doc->setRenderSettings(m_new); }
void SetRenderSettingsCommand::undo() { m_doc->setRenderSettings(m_old); }

int SetRenderSettingsCommand::id() const { return m_interaction != 0 ? kSetRenderSettingsCommandId : -1; }

bool SetRenderSettingsCommand::mergeWith(const QUndoCommand* other)
{
    const auto* o = dynamic_cast<const SetRenderSettingsCommand*>(other);
    if (!o || o->m_interaction != m_interaction || o->m_fields != m_fields)
        return false;
    m_new = o->m_new;
    // A drag back to where it started leaves nothing to undo: the stack drops the step.
    setObsolete(m_new == m_old);
    return true;
}

} // namespace lucent
