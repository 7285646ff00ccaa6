#include "MaterialPanel.h"

#include "ColorButton.h"
#include "SessionSpinBox.h"

#include <QFormLayout>
#include <QLabel>

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {
float linearToSrgb(float c)
{
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
float srgbToLinear(float c)
{
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}
} // namespace

MaterialPanel::MaterialPanel(Document* document, QWidget* parent)
    : QGroupBox(tr("Material"), parent), m_document(document), m_name(new QLabel(this)),
      m_baseColor(new ColorButton(this))
{
    auto* form = new QFormLayout(this);
    m_name->setObjectName(QStringLiteral("materialName"));
    m_name->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("Name"), m_name);
    m_baseColor->setObjectName(QStringLiteral("baseColor"));
    m_baseColor->setDialogTitle(tr("Base Colour"));
    form->addRow(tr("Base colour"), m_baseColor);
    connect(m_baseColor, &ColorButton::colorPicked, this, [this](const QColor& c) {
        const Material* m = current();
        if (!m)
            return;
        glm::vec4 v(srgbToLinear(float(c.redF())), srgbToLinear(float(c.greenF())),
                    srgbToLinear(float(c.blueF())), m->baseColorFactor.a);
        pushFactor(MaterialFactor::BaseColor, v, 0);
    });

    m_alpha = addFactor(tr("Alpha"), QStringLiteral("alpha"), MaterialFactor::BaseColor, 1.0, 0.05);
    m_metallic =
        addFactor(tr("Metallic"), QStringLiteral("metallic"), MaterialFactor::Metallic, 1.0, 0.05);
    m_roughness = addFactor(tr("Roughness"), QStringLiteral("roughness"), MaterialFactor::Roughness,
                            1.0, 0.05);
    m_emissiveStrength = addFactor(tr("Emissive strength"), QStringLiteral("emissiveStrength"),
                                   MaterialFactor::EmissiveStrength, 1e4, 0.5);
    setVisible(false);
}

SessionSpinBox* MaterialPanel::addFactor(const QString& label, const QString& name,
                                         MaterialFactor factor, double maximum, double step)
{
    auto* box = new SessionSpinBox(this);
    box->setObjectName(name);
    box->setRange(0.0, maximum);
    box->setSingleStep(step);
    box->setDecimals(3);
    static_cast<QFormLayout*>(layout())->addRow(label, box);
    connect(box, &SessionSpinBox::edited, this, [this, factor](double v, int interaction) {
        const Material* m = current();
        if (!m)
            return;
        // Alpha lives in the base colour's fourth component.
        glm::vec4 value = factor == MaterialFactor::BaseColor
                              ? glm::vec4(glm::vec3(m->baseColorFactor), float(v))
                              : glm::vec4(float(v));
        pushFactor(factor, value, interaction);
    });
    return box;
}

const Material* MaterialPanel::current() const
{
    const auto& materials = m_document->scene().materials;
    return m_material >= 0 && m_material < int(materials.size()) ? &materials[m_material] : nullptr;
}

void MaterialPanel::pushFactor(MaterialFactor factor, glm::vec4 value, int interaction)
{
    if (SetMaterialFactorCommand::get(*current(), factor) == value)
        return;
    m_document->undoStack()->push(
        new SetMaterialFactorCommand(m_document, m_material, factor, value, interaction));
}

void MaterialPanel::setMaterial(int index)
{
    if (index != m_material)
        for (SessionSpinBox* box : {m_alpha, m_metallic, m_roughness, m_emissiveStrength})
            box->endSession();
    m_material = index;
    refresh();
}

void MaterialPanel::refresh()
{
    const Material* m = current();
    setVisible(m != nullptr);
    if (!m)
        return;
    m_name->setText(m->name.empty() ? tr("(unnamed)") : QString::fromStdString(m->name));
    const glm::vec4& c = m->baseColorFactor;
    m_baseColor->setColor(
        QColor::fromRgbF(linearToSrgb(c.r), linearToSrgb(c.g), linearToSrgb(c.b)));
    m_alpha->setValueQuietly(c.a);
    m_metallic->setValueQuietly(m->metallicFactor);
    m_roughness->setValueQuietly(m->roughnessFactor);
    m_emissiveStrength->setValueQuietly(m->emissiveStrength);
}

} // namespace lucent
