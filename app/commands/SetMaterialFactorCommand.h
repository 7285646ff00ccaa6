#pragma once
#include "document/Document.h"

#include <QUndoCommand>

namespace lucent {

/// The scalar and colour factors of a glTF material that the inspector edits.
enum class MaterialFactor { BaseColor, Metallic, Roughness, Emissive, EmissiveStrength, NormalScale, OcclusionStrength, AlphaCutoff };

/// Sets one factor of a material (a colour uses xyzw, a scalar uses x). Edits within one
/// interaction (one slider drag) merge into a single undo step.
class SetMaterialFactorCommand : public QUndoCommand
{
public:
    SetMaterialFactorCommand(Document* doc, int material, MaterialFactor factor, glm::vec4 value,
                             int interaction = 0, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

    static glm::vec4 get(const Material& m, MaterialFactor f);
    static void set(Material& m, MaterialFactor f, glm::vec4 v);

private:
    Document* m_doc;
    int m_material;
    MaterialFactor m_factor;
    glm::vec4 m_old, m_new;
    int m_interaction;
};

} // namespace lucent
