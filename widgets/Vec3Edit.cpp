#include "Vec3Edit.h"

#include "SessionSpinBox.h"

#include <QHBoxLayout>

namespace lucent {

Vec3Edit::Vec3Edit(const QString& name, double minimum, double maximum, double step, int decimals,
                   QWidget* parent)
    : QWidget(parent)
{
    setObjectName(name);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    const char* axes[3] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
        auto* box = new SessionSpinBox(this);
        box->setObjectName(name + QLatin1String(axes[i]));
        box->setRange(minimum, maximum);
        box->setSingleStep(step);
        box->setDecimals(decimals);
        box->setToolTip(QString::fromLatin1(axes[i]));
        box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        box->setMinimumWidth(40);
        connect(box, &SessionSpinBox::edited, this,
                [this, i](double v, int interaction) { emit edited(i, v, interaction); });
        layout->addWidget(box);
        m_boxes[i] = box;
    }
}

glm::vec3 Vec3Edit::value() const
{
    return {float(m_boxes[0]->value()), float(m_boxes[1]->value()), float(m_boxes[2]->value())};
}

void Vec3Edit::setValueQuietly(const glm::vec3& v)
{
    for (int i = 0; i < 3; ++i)
        m_boxes[i]->setValueQuietly(v[i]);
}

void Vec3Edit::endSession()
{
    for (SessionSpinBox* box : m_boxes)
        box->endSession();
}

} // namespace lucent
