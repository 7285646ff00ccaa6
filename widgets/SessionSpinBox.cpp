#include "SessionSpinBox.h"

#include "commands/CommandIds.h"

#include <cmath>

namespace lucent {

SessionSpinBox::SessionSpinBox(QWidget* parent) : QDoubleSpinBox(parent)
{
    // Typing "1.25" must not push 1, 1.2 and 1.25: values commit on Enter or focus out.
    setKeyboardTracking(false);
    setAccelerated(true);
    connect(this, &QDoubleSpinBox::valueChanged, this, &SessionSpinBox::onValueChanged);
    connect(this, &QAbstractSpinBox::editingFinished, this, &SessionSpinBox::endSession);
}

void SessionSpinBox::setValueQuietly(double v)
{
    if (std::abs(v - value()) < 0.5 * std::pow(10.0, -decimals()))
        return;
    m_quiet = true;
    setValue(v);
    m_quiet = false;
}

void SessionSpinBox::onValueChanged(double v)
{
    if (m_quiet)
        return;
    if (m_interaction == 0)
        m_interaction = nextInteractionId();
    emit edited(v, m_interaction);
}

} // namespace lucent
