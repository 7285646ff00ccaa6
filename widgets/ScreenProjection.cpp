#include "ScreenProjection.h"

#include <algorithm>

namespace lucent {

ScreenProjection::ScreenProjection(const glm::mat4& view, const glm::mat4& projection, QSizeF size)
    : m_view(view), m_projection(projection), m_viewProj(projection * view),
      m_inverseViewProj(glm::inverse(projection * view)),
      m_size(std::max(size.width(), 1.0), std::max(size.height(), 1.0))
{
}

glm::vec3 ScreenProjection::cameraPosition() const
{
    return glm::vec3(glm::inverse(m_view)[3]);
}

bool ScreenProjection::project(const glm::vec3& world, QPointF* pixel) const
{
    glm::vec4 clip = m_viewProj * glm::vec4(world, 1.0f);
    if (clip.w <= 1e-6f)
        return false;
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    *pixel = QPointF((ndc.x * 0.5 + 0.5) * m_size.width(), (0.5 - ndc.y * 0.5) * m_size.height());
    return true;
}

Ray ScreenProjection::ray(QPointF pixel) const
{
    float x = float(pixel.x() / m_size.width() * 2.0 - 1.0);
    float y = float(1.0 - pixel.y() / m_size.height() * 2.0);
    // A point on the near plane and one at mid depth: the far plane may be at infinity.
    glm::vec4 nearPoint = m_inverseViewProj * glm::vec4(x, y, -1.0f, 1.0f);
    glm::vec4 midPoint = m_inverseViewProj * glm::vec4(x, y, 0.5f, 1.0f);
    Ray r;
    r.origin = glm::vec3(nearPoint) / nearPoint.w;
    r.direction = glm::normalize(glm::vec3(midPoint) / midPoint.w - r.origin);
    return r;
}

float ScreenProjection::worldPerPixel(const glm::vec3& world) const
{
    // clip.w is the view depth for a perspective projection and 1 for an orthographic one.
    float w = std::max((m_viewProj * glm::vec4(world, 1.0f)).w, 1e-4f);
    float pixelsPerUnit = m_projection[1][1] * float(m_size.height()) * 0.5f / w;
    return 1.0f / std::max(pixelsPerUnit, 1e-6f);
}

} // namespace lucent
