#pragma once
// Three SessionSpinBoxes for X, Y and Z. Child object names are <name>X, <name>Y, <name>Z.

#include <QWidget>

#include <glm/glm.hpp>

namespace lucent {

class SessionSpinBox;

class Vec3Edit : public QWidget
{
    Q_OBJECT
public:
    Vec3Edit(const QString& name, double minimum, double maximum, double step, int decimals,
             QWidget* parent = nullptr);

    glm::vec3 value() const;
    void setValueQuietly(const glm::vec3& v);
    void endSession();
    SessionSpinBox* component(int i) const { return m_boxes[i]; }

signals:
    /// A user edit of one component. Only that component is reported: the others are shown
    /// rounded, and writing them back would nudge values the user did not touch.
    void edited(int component, double value, int interaction);

private:
    SessionSpinBox* m_boxes[3];
};

} // namespace lucent
