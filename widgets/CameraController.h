#pragma once
// The editor camera: fly (IDKEngine style: hold the right button to look, W/A/S/D to move, Space
// up, Shift faster) and orbit (around a pivot, keeping the pivot where it is on screen), wheel
// dolly and framing. Pure math on a position and yaw/pitch: no Qt events, so it is unit-tested.

#include "scene/RenderScene.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <functional>

namespace lucent {

class CameraController
{
public:
    enum Direction { Forward, Backward, Left, Right, Up, Down, DirectionCount };

    /// Takes position and look direction from the camera's view (roll is dropped) and its lens.
    /// `sceneRadius` scales the fly speed and the closest dolly distance.
    void setCamera(const RenderCamera& camera, float sceneRadius);
    RenderCamera camera() const;
    glm::mat4 view() const;

    glm::vec3 position() const { return m_position; }
    glm::vec3 forward() const;
    glm::vec3 right() const;
    /// The point the camera looks at, `focusDistance()` ahead: the default orbit pivot.
    glm::vec3 focusPoint() const { return m_position + forward() * m_focusDistance; }
    float focusDistance() const { return m_focusDistance; }
    float yaw() const { return m_yaw; }
    float pitch() const { return m_pitch; }

    /// Turns in place (fly look) by a mouse delta in pixels.
    void look(float dxPixels, float dyPixels);
    /// Starts orbiting around `pivot`; the focus distance becomes the distance to it.
    void beginOrbit(const glm::vec3& pivot);
    /// Rotates the camera around the pivot by a mouse delta in pixels.
    void orbit(float dxPixels, float dyPixels);
    /// Moves toward (steps > 0) or away from the focus point; one wheel notch is one step.
    void dolly(float steps);
    /// Keeps the orientation and backs off until a sphere fills the view.
    void frame(const glm::vec3& center, float radius);

    void setHeld(Direction d, bool held) { m_held[d] = held; }
    void setFast(bool fast) { m_fast = fast; }
    void releaseAll();
    bool isMoving() const;
    /// Applies the held directions for `seconds`; returns whether the camera moved.
    bool advance(float seconds);
    float moveSpeed() const { return m_speed; }
    /// Multiplies the fly speed (the wheel does this while flying).
    void scaleMoveSpeed(float factor);
    /// Where a fly move from `from` by `delta` really ends (camera collision); none: it all goes.
    using MoveFilter = std::function<glm::vec3(const glm::vec3& from, const glm::vec3& delta)>;
    void setMoveFilter(MoveFilter filter) { m_moveFilter = std::move(filter); }

private:
    glm::quat orientation() const;
    void setOrientation(float yaw, float pitch);

    glm::vec3 m_position{0.0f, 1.0f, 5.0f};
    float m_yaw = 0.0f;   ///< radians about +Y; 0 looks down -Z
    float m_pitch = 0.0f; ///< radians, clamped short of straight up/down
    float m_focusDistance = 5.0f;
    float m_minFocus = 0.01f;
    glm::vec3 m_pivot{0.0f};
    float m_speed = 2.0f; ///< world units per second
    std::array<bool, DirectionCount> m_held{};
    bool m_fast = false;
    RenderCamera m_lens; ///< projection parameters; its view is ignored
    MoveFilter m_moveFilter;
};

} // namespace lucent
