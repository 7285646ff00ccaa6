#include "ColorButton.h"

#include <QColorDialog>
#include <QPixmap>

namespace lucent {

ColorButton::ColorButton(QWidget* parent) : QPushButton(parent)
{
    connect(this, &QPushButton::clicked, this, &ColorButton::pick);
    setColor(m_color);
}

void ColorButton::setColor(const QColor& color)
{
    m_color = color;
    QPixmap swatch(40, 14);
    swatch.fill(color);
    setIcon(QIcon(swatch));
    setIconSize(swatch.size());
    setText(color.name().toUpper());
}

void ColorButton::pick()
{
    QColor chosen = QColorDialog::getColor(m_color, this, m_title);
    if (!chosen.isValid() || chosen == m_color)
        return;
    setColor(chosen);
    emit colorPicked(chosen);
}

} // namespace lucent
