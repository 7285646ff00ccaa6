#include "VoxelBoundsHandles.h"

#include "commands/CommandIds.h"
#include "commands/SetVoxelGridCommand.h"
#include "document/Document.h"

#include <cmath>

namespace lucent {

void VoxelBoundsHandles::setBox(const glm::vec3& min, const glm::vec3& max)
{
    if (isDragging())
        return; // the drag itself moves the box
    m_min = min;
    m_max = max;
}

glm::vec3 VoxelBoundsHandles::faceCentre(int face) const
{
    glm::vec3 c = 0.5f * (m_min + m_max);
    const int axis = face / 2;
    c[axis] = face % 2 ? m_max[axis] : m_min[axis];
    return c;
}

bool VoxelBoundsHandles::beginDrag(const ScreenProjection& view, QPointF pixel)
{
    double best = kGrabRadius;
    m_face = -1;
    for (int face = 0; face < 6; ++face) {
        QPointF p;
        if (!view.project(faceCentre(face), &p))
            continue;
        const double d = std::hypot(p.x() - pixel.x(), p.y() - pixel.y());
        if (d <= best) {
            best = d;
            m_face = face;
        }
    }
    if (m_face >= 0)
        m_interaction = nextInteractionId();
    return m_face >= 0;
}

void VoxelBoundsHandles::drag(const ScreenProjection& view, QPointF pixel)
{
    if (m_face < 0)
        return;
    // The point on the face's axis line nearest the mouse ray.
    const int axis = m_face / 2;
    glm::vec3 u(0.0f);
    u[axis] = 1.0f;
    const glm::vec3 p0 = faceCentre(m_face);
    const Ray r = view.ray(pixel);
    const glm::vec3 w = p0 - r.origin;
    const float b = glm::dot(u, r.direction), d = glm::dot(u, w), e = glm::dot(r.direction, w);
    const float denom = 1.0f - b * b;
    if (std::abs(denom) < 1e-6f)
        return; // looking along the axis: no depth to drag in
    const float s = (b * e - d) / denom;
    float value = p0[axis] + s;
    // Keep the box the right way out, at least a thousandth of its size thick.
    const float minimumThickness = 1e-3f * std::max(glm::length(m_max - m_min), 1e-6f);
    if (m_face % 2)
        value = std::max(value, m_min[axis] + minimumThickness);
    else
        value = std::min(value, m_max[axis] - minimumThickness);
    if (!std::isfinite(value))
        return;
    (m_face % 2 ? m_max : m_min)[axis] = value;
    VoxelGridSettings g = m_document->scene().editor.render.voxels;
    g.automaticBounds = false;
    g.min = m_min;
    g.max = m_max;
    if (g == m_document->scene().editor.render.voxels)
        return;
    m_document->undoStack()->push(new SetVoxelGridCommand(m_document, g, m_interaction));
}

std::vector<OverlayVertex> VoxelBoundsHandles::lines(const ScreenProjection& view) const
{
    // A small square facing the camera at each face centre, a constant size on screen.
    std::vector<OverlayVertex> out;
    const glm::mat3 toWorld = glm::transpose(glm::mat3(view.view()));
    const glm::vec3 right = toWorld[0], up = toWorld[1];
    for (int face = 0; face < 6; ++face) {
        const glm::vec3 c = faceCentre(face);
        const float h = float(0.6 * kGrabRadius) * view.worldPerPixel(c);
        const glm::vec4 colour = face == m_face ? glm::vec4(1.0f, 0.9f, 0.2f, 1.0f) : glm::vec4(0.3f, 0.85f, 1.0f, 1.0f);
        const glm::vec3 corners[4] = {c + h * (-right - up), c + h * (right - up), c + h * (right + up), c + h * (-right + up)};
        for (int i = 0; i < 4; ++i) {
            out.push_back({corners[i], colour});
            out.push_back({corners[(i + 1) % 4], colour});
        }
    }
    return out;
}

} // namespace lucent
