#include "CameraController.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {
constexpr float kRadiansPerPixel = 0.004f;
constexpr float kMaxPitch = 1.55f; // just short of 90 degrees: lookAt degenerates there
constexpr float kFastFactor = 4.0f;
constexpr float kDollyPerStep = 0.85f;
} // namespace

void CameraController::setCamera(const RenderCamera& camera, float sceneRadius)
{
    m_lens = camera;
    glm::mat4 world = glm::inverse(camera.view);
    m_position = glm::vec3(world[3]);
    glm::vec3 f = -glm::normalize(glm::vec3(world[2]));
    setOrientation(std::atan2(-f.x, -f.z), std::asin(std::clamp(f.y, -1.0f, 1.0f)));
    float radius = std::isfinite(sceneRadius) && sceneRadius > 0.0f ? sceneRadius : 1.0f;
    m_speed = std::max(radius * 0.5f, 0.1f);
    m_minFocus = radius * 0.001f;
    m_focusDistance = std::max(radius, m_minFocus);
    releaseAll();
}

RenderCamera CameraController::camera() const
{
    RenderCamera c = m_lens;
    c.view = view();
    return c;
}

glm::quat CameraController::orientation() const
{
    return glm::angleAxis(m_yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(m_pitch, glm::vec3(1, 0, 0));
}

void CameraController::setOrientation(float yaw, float pitch)
{
    m_yaw = std::remainder(yaw, 2.0f * float(M_PI));
    m_pitch = std::clamp(pitch, -kMaxPitch, kMaxPitch);
}

glm::mat4 CameraController::view() const
{
    glm::mat4 world = glm::translate(glm::mat4(1.0f), m_position) * glm::mat4_cast(orientation());
    return glm::inverse(world);
}

glm::vec3 CameraController::forward() const
{
    return orientation() * glm::vec3(0, 0, -1);
}
glm::vec3 CameraController::right() const
{
    return orientation() * glm::vec3(1, 0, 0);
}

void CameraController::look(float dx, float dy)
{
    setOrientation(m_yaw - dx * kRadiansPerPixel, m_pitch - dy * kRadiansPerPixel);
}

void CameraController::beginOrbit(const glm::vec3& pivot)
{
    m_pivot = pivot;
    float d = glm::dot(pivot - m_position, forward());
    if (d > m_minFocus)
        m_focusDistance = d;
}

void CameraController::orbit(float dx, float dy)
{
    // The camera's offset from the pivot is fixed in camera space, so the pivot keeps its place
    // on screen while the view turns around it.
    glm::vec3 local = glm::inverse(orientation()) * (m_position - m_pivot);
    setOrientation(m_yaw - dx * kRadiansPerPixel, m_pitch - dy * kRadiansPerPixel);
    m_position = m_pivot + orientation() * local;
}

void CameraController::dolly(float steps)
{
    float delta = m_focusDistance * (1.0f - std::pow(kDollyPerStep, steps));
    m_position += forward() * delta;
    // Past the closest distance the camera keeps moving (through the focus) at that pace.
    m_focusDistance = std::max(m_focusDistance - delta, m_minFocus);
}

void CameraController::frame(const glm::vec3& center, float radius)
{
    radius = std::max(radius, 1e-3f);
    float halfFov = std::clamp(m_lens.yfov * 0.5f, 0.05f, 1.5f);
    float distance = m_lens.orthographic ? radius * 2.0f : radius / std::sin(halfFov);
    m_focusDistance = distance;
    m_minFocus = std::min(m_minFocus, radius * 0.001f);
    m_position = center - forward() * distance;
    if (m_lens.orthographic)
        m_lens.ymag = radius;
}

void CameraController::releaseAll()
{
    m_held.fill(false);
    m_fast = false;
}

bool CameraController::isMoving() const
{
    return std::any_of(m_held.begin(), m_held.end(), [](bool h) { return h; });
}

bool CameraController::advance(float seconds)
{
    glm::vec3 move(0.0f);
    const glm::vec3 f = forward(), r = right(), up(0, 1, 0);
    if (m_held[Forward])
        move += f;
    if (m_held[Backward])
        move -= f;
    if (m_held[Right])
        move += r;
    if (m_held[Left])
        move -= r;
    if (m_held[Up])
        move += up;
    if (m_held[Down])
        move -= up;
    if (glm::dot(move, move) < 1e-12f || seconds <= 0.0f)
        return false;
    const glm::vec3 delta = glm::normalize(move) * m_speed * (m_fast ? kFastFactor : 1.0f) * seconds;
    const glm::vec3 to = m_moveFilter ? m_moveFilter(m_position, delta) : m_position + delta;
    const bool moved = to != m_position;
    m_position = to;
    return moved;
}

void CameraController::scaleMoveSpeed(float factor)
{
    m_speed = std::clamp(m_speed * factor, 1e-3f, 1e5f);
}

} // namespace lucent
