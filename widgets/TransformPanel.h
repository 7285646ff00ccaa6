#pragma once
// Translation, rotation (Euler degrees) and scale of one node. Each spin box editing session
// is one undo step (SetTransformCommand merges by interaction id).

#include "document/Document.h"

#include <QGroupBox>

namespace lucent {

class Vec3Edit;

class TransformPanel : public QGroupBox
{
    Q_OBJECT
public:
    explicit TransformPanel(Document* document, QWidget* parent = nullptr);

    void setNode(NodeId id);
    /// Re-reads the node's transform into the spin boxes.
    void refresh();

    Vec3Edit* translationEdit() const { return m_translation; }
    Vec3Edit* rotationEdit() const { return m_rotation; }
    Vec3Edit* scaleEdit() const { return m_scale; }

private:
    enum class Part { Translation, Rotation, Scale };
    void onEdited(Part part, int component, double value, int interaction);

    Document* m_document;
    NodeId m_node = kNoNode;
    Vec3Edit* m_translation;
    Vec3Edit* m_rotation;
    Vec3Edit* m_scale;
    /// The Euler angles last shown, in degrees. Many angle triples give one rotation: while the
    /// node's rotation is still the one these make, they stay as the user typed them.
    glm::vec3 m_eulerDegrees{0.0f};
};

} // namespace lucent
