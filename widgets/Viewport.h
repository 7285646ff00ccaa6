#pragma once
// The 3D view: a QOpenGLWidget hosting the Renderer. It mirrors the Document into a RenderScene
// (rebuilt lazily after Document::changed, uploaded with only the changed parts, posed by
// Document::pose()), drives the camera, the gizmo and click picking (both on the posed scene),
// and reports frame statistics.

// glad must come before any Qt GL header (QOpenGLWidget pulls in qopengl.h).
#include <glad/gl.h>

#include "CameraController.h"
#include "MemoryReport.h"
#include "Gizmo.h"
#include "ScreenProjection.h"
#include "ViewportHandles.h"
#include "VoxelGridImage.h"
#include "document/Document.h"

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>

#include <map>
#include <memory>
#include <optional>
#include <unordered_set>

namespace lucent {

class Renderer;
class SceneBvh;
class PassTimingsOverlay;

class Viewport : public QOpenGLWidget
{
    Q_OBJECT
public:
    explicit Viewport(Document* document, QWidget* parent = nullptr);
    ~Viewport() override;

    Document* document() const { return m_document; }
    CameraController& cameraController();
    Gizmo& gizmo() { return m_gizmo; }
    /// World <-> widget pixel mapping of the current camera.
    ScreenProjection projection();
    /// The scene as the renderer sees it (its CPU copy; built here when GL is not up yet).
    const RenderScene& renderScene();
    /// Null until initializeGL ran, or when the renderer failed to start (see rendererError()).
    Renderer* renderer() const { return m_renderer.get(); }
    /// Looks through camera node `node` (posed by the document's animation) until the user
    /// takes the view back with the mouse; kNoNode stops. Replaying a recorded camera path.
    void setLookThrough(NodeId node);
    NodeId lookThrough() const { return m_lookThrough; }
    /// World-space line segments (vertex pairs) drawn over the scene, one set per owner (the
    /// voxel-grid dock's bounds, the BVH dock's node boxes); an empty set removes the owner's.
    void setOverlayLines(const QString& owner, std::vector<OverlayVertex> lines);
    /// The renderer's pass timings in a Dear ImGui window in the top-right corner (View > Pass
    /// Timings). passTimingsRect(): where the last frame drew it, device pixels; empty when off.
    void setPassTimingsShown(bool on);
    bool passTimingsShown() const { return m_showPassTimings; }
    QRect passTimingsRect() const;
    /// Handles that get left-button drags starting on them before the gizmo (null: none); the
    /// caller keeps them alive while set.
    void setHandles(ViewportHandles* handles);
    /// What setOverlayLines() holds for `owner` (empty when none).
    std::vector<OverlayVertex> overlayLines(const QString& owner) const
    {
        const auto it = m_overlayLines.find(owner);
        return it == m_overlayLines.end() ? std::vector<OverlayVertex>{} : it->second;
    }
    /// One level of VXGI's grid as last voxelized, read back from the GPU: level 0, or level k of
    /// the averaged chain, or (anisotropic mips) level k as seen travelling along `direction`
    /// (0..5: +x, -x, +y, -y, +z, -z). Empty before VXGI has run.
    VoxelLevel readVoxelLevel(int level, int direction = 2);
    QString rendererError() const { return m_rendererError; }
    /// What the viewport holds, per subsystem: its renderer's report (as of the last frame) and
    /// the picking/collision BVH. Before GL starts, only the CPU scene copy.
    MemoryReport memoryReport() const;

    /// Selects what is under a widget pixel (nothing hit: clears the selection).
    NodeId pickAt(QPointF pixel);
    /// Ray queries over renderScene(): built on first use, then kept up to date (only the TLAS
    /// rebuilt when instances move, deformed meshes refitted).
    const SceneBvh& sceneBvh();
    /// Fly-camera collision: the camera is a sphere that slides along what it meets.
    void setCameraCollision(bool on) { m_cameraCollision = on; }
    bool cameraCollision() const { return m_cameraCollision; }
    /// The collision sphere's radius: a little beyond the near plane (no wall is clipped), at
    /// least 0.5% of the scene's radius.
    float collisionRadius() const;
    /// Frames the selection, or the whole scene when nothing is selected.
    void frameSelection();

    QSize sizeHint() const override { return {960, 640}; }

signals:
    /// After each frame: CPU milliseconds of the frame, draw calls, triangles drawn.
    void frameRendered(double milliseconds, int drawCalls, qint64 triangles);
    /// The renderer could not start (shader compile error, missing GL 4.5).
    void rendererFailed(const QString& message);
    /// setLookThrough() changed the camera looked through, or a mouse press took the view back.
    void lookThroughChanged(lucent::NodeId node);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;

private:
    enum class DragMode { None, Fly, Orbit, Gizmo, Handles };

    void onDocumentChanged(ChangeFlags what);
    void onSceneReset();
    /// The document's render settings (SetRenderSettingsCommand, SetVoxelGridCommand, their
    /// undo) copied into the renderer.
    void applyRenderSettings();
    void releaseGl();
    /// Uploads pending changes; the context must be current.
    void uploadPending();
    void ensureCamera();
    void stopDrag();
    bool handleFlyKey(QKeyEvent* event, bool pressed);
    void flyTick();
    glm::vec3 orbitPivot();
    std::unordered_set<std::uint64_t> selectedSubtree() const;

    Document* m_document;
    std::unique_ptr<Renderer> m_renderer;
    NodeId m_lookThrough = kNoNode;
    std::map<QString, std::vector<OverlayVertex>> m_overlayLines; ///< setOverlayLines(), by owner
    bool m_showPassTimings = false;
    std::unique_ptr<PassTimingsOverlay> m_passTimings; ///< made in the first frame that shows it
    ViewportHandles* m_handles = nullptr; ///< setHandles()
    QString m_rendererError;
    unsigned m_pendingChanges = 0;         ///< RenderChange bits not yet uploaded
    std::optional<RenderScene> m_cpuScene; ///< only while there is no renderer
    bool m_cameraNeedsReset = true;

    std::unique_ptr<SceneBvh> m_sceneBvh;
    const RenderScene* m_bvhScene = nullptr; ///< the RenderScene m_sceneBvh was built from
    unsigned m_bvhChanges = 0;               ///< RenderChange bits since its last update
    bool m_cameraCollision = true;
    float m_sceneRadius = 1.0f;

    CameraController m_camera;
    Gizmo m_gizmo;
    DragMode m_drag = DragMode::None;
    QPointF m_lastMouse;
    QTimer m_flyTimer;
    QElapsedTimer m_flyClock;
};

} // namespace lucent
