#pragma once
// Translate / rotate / scale handles on the selected node, drawn as overlay lines. A drag from
// press to release pushes SetTransformCommands under one interaction id, so it is one undo
// step. Translate and rotate work along world axes, scale along the node's own axes.

#include "ScreenProjection.h"
#include "document/Document.h"
#include "passes/OverlayPass.h"

#include <QPointF>

#include <vector>

namespace lucent {

class Gizmo
{
public:
    enum class Mode { Translate, Rotate, Scale };
    static constexpr int kNoAxis = -1;

    explicit Gizmo(Document* document);

    Mode mode() const { return m_mode; }
    void setMode(Mode mode);

    /// Whether there is a node to manipulate (something is selected).
    bool isActive() const;
    /// Axis (0-2) whose handle is under `pixel`, or kNoAxis.
    int hitTest(const ScreenProjection& view, QPointF pixel) const;
    int hoveredAxis() const { return m_hovered; }
    /// Returns whether the highlight changed (the caller repaints).
    bool setHoveredAxis(int axis);

    /// Starts a drag when `pixel` is on a handle; returns whether it was.
    bool beginDrag(const ScreenProjection& view, QPointF pixel);
    /// Moves the dragged handle to `pixel` and pushes the new transform.
    void drag(const ScreenProjection& view, QPointF pixel);
    void endDrag();
    bool isDragging() const { return m_dragAxis != kNoAxis; }
    int dragAxis() const { return m_dragAxis; }

    /// GL_LINES pairs for the overlay pass; empty when nothing is selected.
    std::vector<OverlayVertex> lines(const ScreenProjection& view) const;

    /// Handle length in pixels.
    static constexpr float kScreenSize = 110.0f;
    /// Pixels the mouse must travel before a press becomes a drag.
    static constexpr float kDeadZone = 3.0f;

private:
    struct Frame
    {
        glm::vec3 origin;
        glm::vec3 axes[3]; ///< unit length
        float length;      ///< world length of a handle
    };
    Frame frame(const ScreenProjection& view) const;
    /// Points along the handle of one axis: the shaft for translate/scale, the ring for rotate.
    std::vector<glm::vec3> handlePolyline(const Frame& f, int axis) const;
    bool axisParameter(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis,
                       float* s) const;
    bool ringAngle(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis,
                   float* angle) const;
    Transform draggedTransform(float amount) const;

    Document* m_document;
    Mode m_mode = Mode::Translate;
    int m_hovered = kNoAxis;

    // State of the drag in progress.
    int m_dragAxis = kNoAxis;
    int m_interaction = 0;
    NodeId m_dragNode = kNoNode;
    Transform m_startLocal;
    glm::mat4 m_parentWorld{1.0f};
    Frame m_startFrame{};
    float m_startParameter = 0.0f; ///< axis parameter or ring angle at the press
    float m_lastAngle = 0.0f;
    float m_accumulatedAngle = 0.0f; ///< unwrapped, so a drag can turn past 180 degrees
    QPointF m_pressPixel;
    bool m_moved = false; ///< left the dead zone around the press: a click never edits
};

} // namespace lucent
