#pragma once
// The voxel grid's box in the viewport as six face handles: dragging one moves that face along
// its axis (the point on the axis nearest the mouse ray), each drag one undoable
// SetVoxelGridCommand (the moves within it merge), and makes the bounds explicit.

#include "ViewportHandles.h"

#include <glm/glm.hpp>

namespace lucent {

class Document;

class VoxelBoundsHandles : public ViewportHandles
{
public:
    explicit VoxelBoundsHandles(Document* document) : m_document(document) {}

    /// The box the handles sit on (the grid as laid out now).
    void setBox(const glm::vec3& min, const glm::vec3& max);
    glm::vec3 boxMin() const { return m_min; }
    glm::vec3 boxMax() const { return m_max; }

    bool beginDrag(const ScreenProjection& view, QPointF pixel) override;
    void drag(const ScreenProjection& view, QPointF pixel) override;
    void endDrag() override { m_face = -1; }
    std::vector<OverlayVertex> lines(const ScreenProjection& view) const override;

    bool isDragging() const { return m_face >= 0; }
    /// Pixels from a face's centre that still grab it.
    static constexpr double kGrabRadius = 10.0;

private:
    glm::vec3 faceCentre(int face) const; ///< face 2a: min side of axis a, 2a + 1: max side

    Document* m_document;
    glm::vec3 m_min{-1.0f}, m_max{1.0f};
    int m_face = -1;
    int m_interaction = 0;
};

} // namespace lucent
