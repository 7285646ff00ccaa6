#pragma once
// Handles a dock puts into the viewport (the voxel-grid dock's box faces): a left-button drag
// that starts on one goes to them before the gizmo and picking see it.

#include "passes/OverlayPass.h"
#include "ScreenProjection.h"

#include <QPointF>

#include <vector>

namespace lucent {

class ViewportHandles
{
public:
    virtual ~ViewportHandles() = default;
    /// Starts a drag when `pixel` is on a handle; returns whether it was.
    virtual bool beginDrag(const ScreenProjection& view, QPointF pixel) = 0;
    virtual void drag(const ScreenProjection& view, QPointF pixel) = 0;
    virtual void endDrag() = 0;
    /// What to draw for the handles in this view.
    virtual std::vector<OverlayVertex> lines(const ScreenProjection& view) const = 0;
};

} // namespace lucent
