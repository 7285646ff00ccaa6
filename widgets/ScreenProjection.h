#pragma once
// Maps between world space and the viewport's widget pixels (logical pixels, y down), for
// picking and the gizmo. Independent of GL, so both are testable without a context.

#include "Ray.h"

#include <QPointF>
#include <QSizeF>

#include <glm/glm.hpp>

namespace lucent {

class ScreenProjection
{
public:
    ScreenProjection() = default;
    ScreenProjection(const glm::mat4& view, const glm::mat4& projection, QSizeF size);

    const glm::mat4& view() const { return m_view; }
    const glm::mat4& viewProj() const { return m_viewProj; }
    QSizeF size() const { return m_size; }
    glm::vec3 cameraPosition() const;

    /// Widget pixel of a world point; false when the point is behind the camera.
    bool project(const glm::vec3& world, QPointF* pixel) const;
    /// The ray through a widget pixel, starting on the near plane.
    Ray ray(QPointF pixel) const;
    /// World units one pixel covers at the depth of `world` (for constant screen-size handles).
    float worldPerPixel(const glm::vec3& world) const;

private:
    glm::mat4 m_view{1.0f}, m_projection{1.0f}, m_viewProj{1.0f}, m_inverseViewProj{1.0f};
    QSizeF m_size{1.0, 1.0};
};

} // namespace lucent
