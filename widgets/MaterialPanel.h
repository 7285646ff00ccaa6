#pragma once
// The factors of one material: base colour (+ alpha), metallic, roughness, emissive strength.
// Colours are stored linear (glTF) and shown sRGB-encoded in the swatch and the dialog.

#include "commands/SetMaterialFactorCommand.h"
#include "document/Document.h"

#include <QGroupBox>

class QLabel;

namespace lucent {

class ColorButton;
class SessionSpinBox;

class MaterialPanel : public QGroupBox
{
    Q_OBJECT
public:
    explicit MaterialPanel(Document* document, QWidget* parent = nullptr);

    /// Material index into Scene::materials; -1 hides the panel.
    void setMaterial(int index);
    int material() const { return m_material; }
    void refresh();

    ColorButton* baseColorButton() const { return m_baseColor; }

private:
    SessionSpinBox* addFactor(const QString& label, const QString& name, MaterialFactor factor,
                              double maximum, double step);
    void pushFactor(MaterialFactor factor, glm::vec4 value, int interaction);
    const Material* current() const;

    Document* m_document;
    int m_material = -1;
    QLabel* m_name;
    ColorButton* m_baseColor;
    SessionSpinBox* m_alpha;
    SessionSpinBox* m_metallic;
    SessionSpinBox* m_roughness;
    SessionSpinBox* m_emissiveStrength;
};

} // namespace lucent
