#pragma once
// The traversal-heat colour ramp with its ends, "0" to the count the ramp's top stands for:
// the legend under the heat images of the path-trace and BVH docks.

#include <QWidget>

class QLabel;

namespace lucent {

class HeatLegend : public QWidget
{
    Q_OBJECT
public:
    explicit HeatLegend(QWidget* parent = nullptr);
    /// The ramp's top stands for `nodes` BVH nodes per camera ray (pathTraceHeatScale).
    void setScale(float nodes);
    QString scaleText() const;

private:
    QLabel* m_max = nullptr;
};

} // namespace lucent
