#include "TransformPanel.h"

#include "Vec3Edit.h"
#include "commands/SetTransformCommand.h"

#include <QFormLayout>

#include <glm/gtc/epsilon.hpp>
#include <glm/gtc/quaternion.hpp>

namespace lucent {

namespace {
glm::quat fromEulerDegrees(const glm::vec3& degrees)
{
    return glm::quat(glm::radians(degrees));
}

bool sameRotation(const glm::quat& a, const glm::quat& b)
{
    constexpr float eps = 1e-6f;
    return glm::all(glm::epsilonEqual(a, b, eps)) || glm::all(glm::epsilonEqual(a, -b, eps));
}
} // namespace

TransformPanel::TransformPanel(Document* document, QWidget* parent)
    : QGroupBox(tr("Transform"), parent), m_document(document),
      m_translation(new Vec3Edit(QStringLiteral("translation"), -1e6, 1e6, 0.1, 4, this)),
      m_rotation(new Vec3Edit(QStringLiteral("rotation"), -360.0, 360.0, 5.0, 2, this)),
      m_scale(new Vec3Edit(QStringLiteral("scale"), -1e4, 1e4, 0.1, 4, this))
{
    auto* form = new QFormLayout(this);
    form->addRow(tr("Translation"), m_translation);
    form->addRow(tr("Rotation (°)"), m_rotation);
    form->addRow(tr("Scale"), m_scale);
    connect(m_translation, &Vec3Edit::edited, this,
            [this](int c, double v, int id) { onEdited(Part::Translation, c, v, id); });
    connect(m_rotation, &Vec3Edit::edited, this,
            [this](int c, double v, int id) { onEdited(Part::Rotation, c, v, id); });
    connect(m_scale, &Vec3Edit::edited, this,
            [this](int c, double v, int id) { onEdited(Part::Scale, c, v, id); });
}

void TransformPanel::setNode(NodeId id)
{
    if (id != m_node) {
        m_translation->endSession();
        m_rotation->endSession();
        m_scale->endSession();
        const Node* n = m_document->scene().node(id);
        m_eulerDegrees =
            n ? glm::degrees(glm::eulerAngles(n->transform.rotation)) : glm::vec3(0.0f);
    }
    m_node = id;
    refresh();
}

void TransformPanel::refresh()
{
    const Node* n = m_document->scene().node(m_node);
    setEnabled(n != nullptr);
    if (!n)
        return;
    const Transform& t = n->transform;
    if (!sameRotation(fromEulerDegrees(m_eulerDegrees), t.rotation))
        m_eulerDegrees = glm::degrees(glm::eulerAngles(t.rotation));
    m_translation->setValueQuietly(t.translation);
    m_rotation->setValueQuietly(m_eulerDegrees);
    m_scale->setValueQuietly(t.scale);
}

void TransformPanel::onEdited(Part part, int component, double value, int interaction)
{
    const Node* n = m_document->scene().node(m_node);
    if (!n)
        return;
    Transform t = n->transform;
    switch (part) {
    case Part::Translation:
        t.translation[component] = float(value);
        break;
    case Part::Rotation:
        m_eulerDegrees[component] = float(value);
        t.rotation = glm::normalize(fromEulerDegrees(m_eulerDegrees));
        break;
    case Part::Scale:
        t.scale[component] = float(value);
        break;
    }
    if (t == n->transform)
        return;
    m_document->undoStack()->push(new SetTransformCommand(m_document, m_node, t, interaction));
}

} // namespace lucent
