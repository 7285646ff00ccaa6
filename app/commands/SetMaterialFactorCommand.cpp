#include "SetMaterialFactorCommand.h"

#include "CommandIds.h"

#include <QCoreApplication>

namespace lucent {

SetMaterialFactorCommand::SetMaterialFactorCommand(Document* doc, int material, MaterialFactor factor,
                                                   glm::vec4 value, int interaction, QUndoCommand* parent)
    : QUndoCommand(parent), m_doc(doc), m_material(material), m_factor(factor), m_new(value),
      m_interaction(interaction)
{
    const auto& mats = doc->scene().materials;
    if (material < 0 || material >= int(mats.size())) {
        setObsolete(true);
        return;
    }
    m_old = get(mats[material], factor);
    setText(QCoreApplication::translate("Commands", "Edit material \"%1\"")
                .arg(QString::fromStdString(mats[material].name)));
}

glm::vec4 SetMaterialFactorCommand::get(const Material& m, MaterialFactor f)
{
    switch (f) {
    case MaterialFactor::BaseColor: return m.baseColorFactor;
    case MaterialFactor::Metallic: return glm::vec4(m.metallicFactor);
    case MaterialFactor::Roughness: return glm::vec4(m.roughnessFactor);
    case MaterialFactor::Emissive: return glm::vec4(m.emissiveFactor, 0.0f);
    case MaterialFactor::EmissiveStrength: return glm::vec4(m.emissiveStrength);
    case MaterialFactor::NormalScale: return glm::vec4(m.normalScale);
    case MaterialFactor::OcclusionStrength: return glm::vec4(m.occlusionStrength);
    case MaterialFactor::AlphaCutoff: return glm::vec4(m.alphaCutoff);
    }
    return {};
}

void SetMaterialFactorCommand::set(Material& m, MaterialFactor f, glm::vec4 v)
{
    switch (f) {
    case MaterialFactor::BaseColor: m.baseColorFactor = v; break;
    case MaterialFactor::Metallic: m.metallicFactor = v.x; break;
    case MaterialFactor::Roughness: m.roughnessFactor = v.x; break;
    case MaterialFactor::Emissive: m.emissiveFactor = glm::vec3(v); break;
    case MaterialFactor::EmissiveStrength: m.emissiveStrength = v.x; break;
    case MaterialFactor::NormalScale: m.normalScale = v.x; break;
    case MaterialFactor::OcclusionStrength: m.occlusionStrength = v.x; break;
    case MaterialFactor::AlphaCutoff: m.alphaCutoff = v.x; break;
    }
}

void SetMaterialFactorCommand::redo()
{
    Material m = m_doc->scene().materials[m_material];
    set(m, m_factor, m_new);
    m_doc->setMaterial(m_material, m);
}

void SetMaterialFactorCommand::undo()
{
    Material m = m_doc->scene().materials[m_material];
    set(m, m_factor, m_old);
    m_doc->setMaterial(m_material, m);
}

int SetMaterialFactorCommand::id() const { return m_interaction ? kSetMaterialCommandId : -1; }

bool SetMaterialFactorCommand::mergeWith(const QUndoCommand* other)
{
    auto* o = static_cast<const SetMaterialFactorCommand*>(other);
    if (o->m_material != m_material || o->m_factor != m_factor || o->m_interaction != m_interaction)
        return false;
    m_new = o->m_new;
    return true;
}

} // namespace lucent
