#include "Gizmo.h"

#include "commands/CommandIds.h"
#include "commands/SetTransformCommand.h"

#include <QLineF>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

constexpr float kPickPixels = 8.0f;
constexpr int kRingSegments = 64;
const glm::vec4 kAxisColors[3] = {
    {0.92f, 0.25f, 0.25f, 1.0f}, {0.35f, 0.85f, 0.3f, 1.0f}, {0.3f, 0.5f, 1.0f, 1.0f}};
const glm::vec4 kHighlight{1.0f, 0.85f, 0.15f, 1.0f};

glm::vec3 anyPerpendicular(const glm::vec3& v)
{
    glm::vec3 other = std::abs(v.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(v, other));
}

float distanceToSegment(QPointF p, QPointF a, QPointF b)
{
    QPointF ab = b - a, ap = p - a;
    double len2 = QPointF::dotProduct(ab, ab);
    double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / len2, 0.0, 1.0) : 0.0;
    QPointF d = p - (a + ab * t);
    return float(std::sqrt(QPointF::dotProduct(d, d)));
}

/// Rotation part of a matrix that may carry scale.
glm::quat rotationOf(const glm::mat4& m)
{
    glm::mat3 r(glm::normalize(glm::vec3(m[0])), glm::normalize(glm::vec3(m[1])),
                glm::normalize(glm::vec3(m[2])));
    if (glm::determinant(r) < 0.0f)
        r[2] = -r[2];
    return glm::normalize(glm::quat_cast(r));
}

void addLine(std::vector<OverlayVertex>& out, const glm::vec3& a, const glm::vec3& b,
             const glm::vec4& c)
{
    out.push_back({a, c});
    out.push_back({b, c});
}

} // namespace

Gizmo::Gizmo(Document* document) : m_document(document) {}

void Gizmo::setMode(Mode mode)
{
    if (isDragging())
        return; // a drag finishes in the mode it started in
    m_mode = mode;
}

bool Gizmo::isActive() const
{
    return m_document->scene().node(m_document->selectedNode()) != nullptr;
}

bool Gizmo::setHoveredAxis(int axis)
{
    if (axis == m_hovered)
        return false;
    m_hovered = axis;
    return true;
}

Gizmo::Frame Gizmo::frame(const ScreenProjection& view) const
{
    const Scene& scene = m_document->scene();
    glm::mat4 world = scene.worldMatrix(m_document->selectedNode());
    Frame f;
    f.origin = glm::vec3(world[3]);
    for (int i = 0; i < 3; ++i) {
        glm::vec3 local = glm::vec3(world[i]);
        bool useLocal = m_mode == Mode::Scale && glm::dot(local, local) > 1e-12f;
        f.axes[i] = useLocal ? glm::normalize(local) : glm::vec3(i == 0, i == 1, i == 2);
    }
    f.length = view.worldPerPixel(f.origin) * kScreenSize;
    return f;
}

std::vector<glm::vec3> Gizmo::handlePolyline(const Frame& f, int axis) const
{
    std::vector<glm::vec3> points;
    if (m_mode == Mode::Rotate) {
        glm::vec3 u = anyPerpendicular(f.axes[axis]);
        glm::vec3 w = glm::cross(f.axes[axis], u);
        for (int i = 0; i <= kRingSegments; ++i) {
            float a = float(i) / kRingSegments * 2.0f * float(M_PI);
            points.push_back(f.origin + (u * std::cos(a) + w * std::sin(a)) * f.length);
        }
    } else {
        // The shaft starts a little off the centre so the three handles are told apart there.
        points.push_back(f.origin + f.axes[axis] * (f.length * 0.15f));
        points.push_back(f.origin + f.axes[axis] * f.length);
    }
    return points;
}

int Gizmo::hitTest(const ScreenProjection& view, QPointF pixel) const
{
    if (!isActive())
        return kNoAxis;
    Frame f = frame(view);
    int best = kNoAxis;
    float bestDistance = kPickPixels;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<glm::vec3> points = handlePolyline(f, axis);
        QPointF prev;
        bool prevVisible = false;
        for (const glm::vec3& p : points) {
            QPointF px;
            bool visible = view.project(p, &px);
            if (visible && prevVisible) {
                float d = distanceToSegment(pixel, prev, px);
                if (d < bestDistance) {
                    bestDistance = d;
                    best = axis;
                }
            }
            prev = px;
            prevVisible = visible;
        }
    }
    return best;
}

bool Gizmo::axisParameter(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis,
                          float* s) const
{
    // Closest point on the axis line to the mouse ray.
    glm::vec3 w0 = origin - ray.origin;
    float b = glm::dot(axis, ray.direction);
    float d = glm::dot(axis, w0);
    float e = glm::dot(ray.direction, w0);
    float denom = 1.0f - b * b;
    if (denom < 1e-5f)
        return false; // axis points at the camera: no stable answer
    *s = (b * e - d) / denom;
    return std::isfinite(*s);
}

bool Gizmo::ringAngle(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis,
                      float* angle) const
{
    float facing = glm::dot(ray.direction, axis);
    if (std::abs(facing) < 1e-4f)
        return false; // ring seen edge-on
    float t = glm::dot(origin - ray.origin, axis) / facing;
    glm::vec3 v = ray.at(t) - origin;
    glm::vec3 u = anyPerpendicular(axis);
    glm::vec3 w = glm::cross(axis, u);
    *angle = std::atan2(glm::dot(v, w), glm::dot(v, u));
    return std::isfinite(*angle);
}

bool Gizmo::beginDrag(const ScreenProjection& view, QPointF pixel)
{
    int axis = hitTest(view, pixel);
    if (axis == kNoAxis)
        return false;
    const Scene& scene = m_document->scene();
    const Node* node = scene.node(m_document->selectedNode());
    Frame f = frame(view);
    Ray ray = view.ray(pixel);
    float start = 0.0f;
    bool ok = m_mode == Mode::Rotate ? ringAngle(ray, f.origin, f.axes[axis], &start)
                                     : axisParameter(ray, f.origin, f.axes[axis], &start);
    if (!ok)
        return false;
    m_dragAxis = axis;
    m_dragNode = node->id;
    m_interaction = nextInteractionId();
    m_startLocal = node->transform;
    m_parentWorld = node->parent != kNoNode ? scene.worldMatrix(node->parent) : glm::mat4(1.0f);
    m_startFrame = f;
    m_startParameter = start;
    m_lastAngle = start;
    m_accumulatedAngle = 0.0f;
    m_pressPixel = pixel;
    m_moved = false;
    return true;
}

Transform Gizmo::draggedTransform(float amount) const
{
    Transform t = m_startLocal;
    const glm::vec3 axis = m_startFrame.axes[m_dragAxis];
    switch (m_mode) {
    case Mode::Translate: {
        glm::vec3 world = m_startFrame.origin + axis * amount;
        t.translation = glm::vec3(glm::inverse(m_parentWorld) * glm::vec4(world, 1.0f));
        break;
    }
    case Mode::Rotate: {
        // A world-axis rotation expressed in the parent's frame, applied before the local one.
        glm::quat parent = rotationOf(m_parentWorld);
        glm::quat world = glm::angleAxis(amount, axis);
        t.rotation = glm::normalize(glm::inverse(parent) * world * parent * m_startLocal.rotation);
        break;
    }
    case Mode::Scale: {
        // Dragging one handle length outward doubles the scale; inward shrinks toward zero.
        float factor = std::max((m_startFrame.length + amount) / m_startFrame.length, 1e-3f);
        t.scale[m_dragAxis] = m_startLocal.scale[m_dragAxis] * factor;
        break;
    }
    }
    return t;
}

void Gizmo::drag(const ScreenProjection& view, QPointF pixel)
{
    if (!isDragging())
        return;
    if (!m_document->scene().node(m_dragNode)) {
        endDrag(); // deleted under the drag (an undo, a shortcut)
        return;
    }
    if (!m_moved) {
        if (QLineF(m_pressPixel, pixel).length() < kDeadZone)
            return;
        m_moved = true;
    }
    Ray ray = view.ray(pixel);
    const glm::vec3 axis = m_startFrame.axes[m_dragAxis];
    float amount = 0.0f;
    if (m_mode == Mode::Rotate) {
        float angle = 0.0f;
        if (!ringAngle(ray, m_startFrame.origin, axis, &angle))
            return;
        m_accumulatedAngle += std::remainder(angle - m_lastAngle, 2.0f * float(M_PI));
        m_lastAngle = angle;
        amount = m_accumulatedAngle;
    } else {
        float s = 0.0f;
        if (!axisParameter(ray, m_startFrame.origin, axis, &s))
            return;
        amount = s - m_startParameter;
    }
    Transform t = draggedTransform(amount);
    const Node* node = m_document->scene().node(m_dragNode);
    if (node->transform == t)
        return;
    m_document->undoStack()->push(
        new SetTransformCommand(m_document, m_dragNode, t, m_interaction));
}

void Gizmo::endDrag()
{
    m_dragAxis = kNoAxis;
    m_dragNode = kNoNode;
    m_interaction = 0;
}

std::vector<OverlayVertex> Gizmo::lines(const ScreenProjection& view) const
{
    std::vector<OverlayVertex> out;
    if (!isActive())
        return out;
    Frame f = frame(view);
    for (int axis = 0; axis < 3; ++axis) {
        bool lit = axis == m_dragAxis || (!isDragging() && axis == m_hovered);
        glm::vec4 color = lit ? kHighlight : kAxisColors[axis];
        std::vector<glm::vec3> points = handlePolyline(f, axis);
        if (m_mode != Mode::Rotate)
            points.front() = f.origin; // drawn from the centre; picked from a little off it
        for (std::size_t i = 1; i < points.size(); ++i)
            addLine(out, points[i - 1], points[i], color);
        if (m_mode == Mode::Rotate)
            continue;
        const glm::vec3 a = f.axes[axis];
        const glm::vec3 tip = f.origin + a * f.length;
        const glm::vec3 p = anyPerpendicular(a), q = glm::cross(a, p);
        if (m_mode == Mode::Translate) {
            // Arrow head: four lines from the tip back to a square around the shaft.
            glm::vec3 base = tip - a * (f.length * 0.18f);
            float r = f.length * 0.06f;
            glm::vec3 corners[4] = {base + p * r, base + q * r, base - p * r, base - q * r};
            for (int i = 0; i < 4; ++i) {
                addLine(out, tip, corners[i], color);
                addLine(out, corners[i], corners[(i + 1) % 4], color);
            }
        } else {
            // Scale: a small cube at the end of the shaft.
            float h = f.length * 0.05f;
            auto corner = [&](int c) {
                return tip + a * ((c & 1) ? h : -h) + p * ((c & 2) ? h : -h) +
                       q * ((c & 4) ? h : -h);
            };
            for (int c = 0; c < 8; ++c)
                for (int bit = 1; bit < 8; bit <<= 1)
                    if (!(c & bit))
                        addLine(out, corner(c), corner(c | bit), color);
        }
    }
    return out;
}

} // namespace lucent
