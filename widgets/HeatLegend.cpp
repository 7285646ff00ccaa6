#include "HeatLegend.h"

#include "PathTraceDisplay.h"

#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QPixmap>

#include <algorithm>

namespace lucent {

namespace {
QPixmap heatRamp(int width, int height)
{
    QImage strip(width, 1, QImage::Format_RGB32);
    for (int x = 0; x < width; ++x)
        strip.setPixel(x, 0, pathTraceHeatColour(float(x) / float(std::max(width - 1, 1))));
    return QPixmap::fromImage(strip.scaled(width, height));
}
} // namespace

HeatLegend::HeatLegend(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(new QLabel(QStringLiteral("0"), this));
    auto* ramp = new QLabel(this);
    ramp->setPixmap(heatRamp(120, 12));
    layout->addWidget(ramp);
    m_max = new QLabel(this);
    layout->addWidget(m_max);
}

void HeatLegend::setScale(float nodes) { m_max->setText(tr("%1 nodes").arg(double(nodes), 0, 'f', 0)); }

QString HeatLegend::scaleText() const { return m_max->text(); }

} // namespace lucent
