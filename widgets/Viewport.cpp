#include "Viewport.h"

#include "passes/VoxelizePass.h"

#include "Aabb.h"
#include "Picker.h"
#include "PassTimingsOverlay.h"
#include "Renderer.h"
#include "bvh/SceneBvh.h"
#include "bvh/SceneCollider.h"
#include "ShaderRoot.h"
#include "document/RenderSceneBuilder.h"

#include <QCoreApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace lucent {

Viewport::Viewport(Document* document, QWidget* parent)
    : QOpenGLWidget(parent), m_document(document), m_gizmo(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // hover highlight of the gizmo handles
    m_pendingChanges = RenderChangeAll;
    m_flyTimer.setInterval(16);
    connect(&m_flyTimer, &QTimer::timeout, this, &Viewport::flyTick);
    connect(document, &Document::changed, this, &Viewport::onDocumentChanged);
    connect(document, &Document::sceneReset, this, &Viewport::onSceneReset);
    // Render settings and grid edits (undoable, in the document) reach the renderer: the
    // document's settings are the only ones, the renderer draws with a copy of them.
    connect(document, &Document::voxelGridChanged, this, &Viewport::applyRenderSettings);
    connect(document, &Document::renderSettingsChanged, this, &Viewport::applyRenderSettings);
    connect(document, &Document::selectionChanged, this, [this] { update(); });
    m_camera.setMoveFilter([this](const glm::vec3& from, const glm::vec3& delta) {
        if (!m_cameraCollision)
            return from + delta;
        const SceneBvh& bvh = sceneBvh();
        return SceneCollider(bvh, renderScene()).moveSphere(from, delta, collisionRadius());
    });
}

Viewport::~Viewport()
{
    // The base class destroys the context after this object is gone: no slot may run then.
    if (context())
        disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl);
    releaseGl();
}

// ---- document -> render scene ---------------------------------------------------------------

void Viewport::onDocumentChanged(ChangeFlags what)
{
    unsigned changes = RenderSceneBuilder::renderChanges(what);
    if (changes == 0)
        return; // a rename: nothing to draw differently
    // Skinned and morphed vertices are deformed on the CPU from the node transforms: a new pose,
    // or a joint moved by an edit, re-deforms them.
    if ((changes & RenderChangeInstances) && RenderSceneBuilder::deforms(m_document->scene()))
        changes |= RenderChangeGeometry;
    m_pendingChanges |= changes;
    m_bvhChanges |= changes;
    m_cpuScene.reset();
    update();
}

void Viewport::setLookThrough(NodeId node)
{
    if (node == m_lookThrough)
        return;
    m_lookThrough = node;
    update();
    emit lookThroughChanged(node);
}

void Viewport::applyRenderSettings()
{
    if (m_renderer)
        m_renderer->settings() = m_document->scene().editor.render;
    update();
}

VoxelLevel Viewport::readVoxelLevel(int level, int direction)
{
    VoxelLevel out;
    if (!m_renderer)
        return out;
    makeCurrent();
    const VoxelizePass& voxels = m_renderer->voxels();
    const VoxelGridLayout& layout = voxels.layout();
    if (!layout.empty() && voxels.grid().id() != 0 && level >= 0) {
        // The anisotropic chains hold grid level k at their level k - 1.
        const bool directional = layout.anisotropic && level > 0;
        const gl::Texture& t = directional ? voxels.anisotropic(std::clamp(direction, 0, 5)) : voxels.grid();
        const int texLevel = directional ? level - 1 : level;
        if (texLevel < t.levels()) {
            out.size = glm::max(glm::ivec3(t.width(), t.height(), t.depth()) >> texLevel, glm::ivec3(1));
            out.min = layout.min;
            out.max = layout.max;
            out.rgba.resize(std::size_t(out.size.x) * out.size.y * out.size.z * 4);
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glGetTextureImage(t.id(), texLevel, GL_RGBA, GL_FLOAT, GLsizei(out.rgba.size() * sizeof(float)), out.rgba.data());
        }
    }
    doneCurrent();
    return out;
}

void Viewport::setHandles(ViewportHandles* handles)
{
    if (m_drag == DragMode::Handles)
        stopDrag();
    m_handles = handles;
    update();
}

void Viewport::setPassTimingsShown(bool on)
{
    m_showPassTimings = on;
    update();
}

QRect Viewport::passTimingsRect() const
{
    return m_showPassTimings && m_passTimings ? m_passTimings->lastRect() : QRect();
}

void Viewport::setOverlayLines(const QString& owner, std::vector<OverlayVertex> lines)
{
    if (lines.empty())
        m_overlayLines.erase(owner);
    else
        m_overlayLines[owner] = std::move(lines);
    update();
}

void Viewport::onSceneReset()
{
    if (m_drag == DragMode::Gizmo)
        m_gizmo.endDrag();
    if (m_drag == DragMode::Handles)
        stopDrag();
    if (m_renderer)
        m_renderer->settings() = m_document->scene().editor.render; // as saved with the file
    m_cameraNeedsReset = true;
    m_sceneBvh.reset(); // another scene: built afresh on the next pick or fly step
    update();
}

void Viewport::uploadPending()
{
    if (!m_renderer || m_pendingChanges == 0)
        return;
    const Scene& scene = m_document->scene();
    const Pose& pose = m_document->pose();
    m_renderer->editScene(
        [&](RenderScene& rs) { RenderSceneBuilder::refresh(scene, rs, m_pendingChanges, &pose); },
        m_pendingChanges);
    m_pendingChanges = 0;
}

const RenderScene& Viewport::renderScene()
{
    if (m_renderer) {
        if (m_pendingChanges) {
            // Outside paintGL the widget's context is not current; the upload needs it.
            bool mustBind = QOpenGLContext::currentContext() != context();
            if (mustBind)
                makeCurrent();
            uploadPending();
            if (mustBind)
                doneCurrent();
        }
        return m_renderer->scene();
    }
    if (!m_cpuScene)
        m_cpuScene = RenderSceneBuilder::build(m_document->scene(), &m_document->pose());
    return *m_cpuScene;
}

// ---- camera ----------------------------------------------------------------------------------

void Viewport::ensureCamera()
{
    if (!m_cameraNeedsReset)
        return;
    m_cameraNeedsReset = false;
    const RenderScene& rs = renderScene();
    // The view saved with the file, else the scene's first camera, else one that frames it.
    RenderCamera camera;
    if (const auto& saved = m_document->scene().editor.view)
        camera = *saved;
    else if (!RenderSceneBuilder::sceneCamera(m_document->scene(), std::string(), &camera))
        camera = RenderSceneBuilder::framingCamera(rs);
    Aabb bounds = Aabb::ofScene(rs);
    m_sceneRadius = bounds.valid() ? bounds.radius() : 1.0f;
    m_camera.setCamera(camera, m_sceneRadius);
}

CameraController& Viewport::cameraController()
{
    ensureCamera();
    return m_camera;
}

ScreenProjection Viewport::projection()
{
    ensureCamera();
    float aspect = float(std::max(width(), 1)) / float(std::max(height(), 1));
    return ScreenProjection(m_camera.view(), m_camera.camera().projection(aspect), QSizeF(size()));
}

std::unordered_set<std::uint64_t> Viewport::selectedSubtree() const
{
    std::unordered_set<std::uint64_t> ids;
    const Scene& scene = m_document->scene();
    if (!scene.node(m_document->selectedNode()))
        return ids;
    for (const Node& n : scene.extractSubtree(m_document->selectedNode()).nodes)
        ids.insert(n.id);
    return ids;
}

glm::vec3 Viewport::orbitPivot()
{
    NodeId selected = m_document->selectedNode();
    if (!m_document->scene().node(selected))
        return m_camera.focusPoint();
    Aabb box = Aabb::ofNodes(renderScene(), selectedSubtree());
    return box.valid() ? box.center() : glm::vec3(m_document->scene().worldMatrix(selected)[3]);
}

void Viewport::frameSelection()
{
    ensureCamera();
    const Scene& scene = m_document->scene();
    NodeId selected = m_document->selectedNode();
    Aabb box = scene.node(selected) ? Aabb::ofNodes(renderScene(), selectedSubtree())
                                    : Aabb::ofScene(renderScene());
    if (box.valid()) {
        m_camera.frame(box.center(), box.radius());
    } else if (scene.node(selected)) {
        // A light, camera or empty: frame a unit sphere around where it is.
        m_camera.frame(glm::vec3(scene.worldMatrix(selected)[3]), 1.0f);
    } else {
        return;
    }
    update();
}

MemoryReport Viewport::memoryReport() const
{
    MemoryReport r;
    if (m_renderer)
        r = m_renderer->memoryReport();
    else if (m_cpuScene)
        r.addCpu(MemorySubsystem::Geometry, vectorBytes(m_cpuScene->vertices) + vectorBytes(m_cpuScene->indices));
    if (m_sceneBvh)
        r.addCpu(MemorySubsystem::Bvh, m_sceneBvh->bytes());
    return r;
}

// ---- picking and collision -------------------------------------------------------------------

const SceneBvh& Viewport::sceneBvh()
{
    const RenderScene& rs = renderScene();
    // Medium quality: a click or the first fly step waits for the build; ray speed hardly
    // matters for one ray per click.
    if (!m_sceneBvh || m_bvhScene != &rs) {
        m_sceneBvh = std::make_unique<SceneBvh>(SceneBvhOptions{BvhQuality::Medium});
        m_sceneBvh->build(rs);
        m_bvhScene = &rs;
    } else if (m_bvhChanges) {
        m_sceneBvh->update(rs, m_bvhChanges);
    }
    m_bvhChanges = 0;
    return *m_sceneBvh;
}

float Viewport::collisionRadius() const
{
    return std::max(1.5f * m_camera.camera().znear, 0.005f * m_sceneRadius);
}

NodeId Viewport::pickAt(QPointF pixel)
{
    const ScreenProjection view = projection();
    const SceneBvh& bvh = sceneBvh();
    PickHit hit = Picker::pick(bvh, renderScene(), view.ray(pixel));
    m_document->setSelectedNode(hit.node);
    return hit.node;
}

// ---- GL --------------------------------------------------------------------------------------

void Viewport::initializeGL()
{
    m_rendererError.clear();
    auto load = [](void* ctx, const char* name) {
        return reinterpret_cast<GLADapiproc>(
            static_cast<QOpenGLContext*>(ctx)->getProcAddress(name));
    };
    if (!gladLoadGLUserPtr(load, QOpenGLContext::currentContext())) {
        m_rendererError = tr("Could not load the OpenGL 4.5 functions.");
        emit rendererFailed(m_rendererError);
        return;
    }
    // A floating or re-parented widget gets a new context: free the old one's resources first.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl,
            Qt::UniqueConnection);
    try {
        auto exeDir = std::filesystem::path(QCoreApplication::applicationDirPath().toStdString());
        m_renderer = std::make_unique<Renderer>(findShaderRoot(exeDir));
    } catch (const std::exception& e) {
        m_rendererError = tr("The renderer could not start: %1").arg(QString::fromUtf8(e.what()));
        emit rendererFailed(m_rendererError);
        return;
    }
    m_renderer->settings() = m_document->scene().editor.render;
    m_pendingChanges = RenderChangeAll;
    m_cpuScene.reset(); // the renderer holds the CPU copy from now on
    uploadPending();
}

void Viewport::releaseGl()
{
    if (!m_renderer)
        return;
    makeCurrent();
    if (m_passTimings)
        m_passTimings->release(); // its GL objects go with this context
    m_passTimings.reset();
    m_renderer.reset();
    m_pendingChanges = RenderChangeAll; // a new context starts from scratch
    doneCurrent();
}

void Viewport::paintGL()
{
    QElapsedTimer timer;
    timer.start();
    if (!m_renderer) {
        glClearColor(0.25f, 0.1f, 0.1f, 1.0f); // visibly not a scene: the error is reported
        glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    uploadPending();
    ensureCamera();
    if (const Node* n = m_document->scene().node(m_lookThrough); n && n->camera >= 0) {
        // The view follows the camera node as the clip poses it; it stays there afterwards.
        RenderCamera c;
        if (RenderSceneBuilder::sceneCamera(m_document->scene(), n->name, &c, &m_document->pose()))
            m_camera.setCamera(c, m_sceneRadius);
    }
    const qreal dpr = devicePixelRatioF();
    const int w = std::max(1, int(width() * dpr)), h = std::max(1, int(height() * dpr));
    m_renderer->render(m_camera.camera(), w, h);
    std::vector<OverlayVertex> lines = m_gizmo.lines(projection());
    for (const auto& [owner, extra] : m_overlayLines)
        lines.insert(lines.end(), extra.begin(), extra.end());
    if (m_handles) {
        const std::vector<OverlayVertex> handles = m_handles->lines(projection());
        lines.insert(lines.end(), handles.begin(), handles.end());
    }
    m_renderer->present(defaultFramebufferObject(), w, h, m_document->selectedNode(), lines);
    if (m_showPassTimings) {
        if (!m_passTimings)
            m_passTimings = std::make_unique<PassTimingsOverlay>();
        m_passTimings->draw(m_renderer->passTimings(), defaultFramebufferObject(), w, h, float(dpr),
                            m_renderer->capabilities().softwareRasterizer);
    }
    // Leave no program or vertex array bound for Qt's own compositing of the widget.
    glBindVertexArray(0);
    glUseProgram(0);
    const FrameStats& stats = m_renderer->stats();
    emit frameRendered(double(timer.nsecsElapsed()) / 1e6, stats.drawCalls,
                       qint64(stats.triangles));
    // VXGI's temporal accumulation refines a still view over several frames: draw the next one
    // once the event loop has handled input (a camera move restarts the count anyway).
    if (m_renderer->needsMoreFrames())
        QTimer::singleShot(0, this, qOverload<>(&QWidget::update));
}

// ---- input -----------------------------------------------------------------------------------

void Viewport::mousePressEvent(QMouseEvent* event)
{
    if (m_drag != DragMode::None)
        return; // a second button during a drag changes nothing
    ensureCamera();
    if (m_lookThrough != kNoNode) {
        m_lookThrough = kNoNode; // the user takes the view back
        emit lookThroughChanged(kNoNode);
    }
    m_lastMouse = event->position();
    const bool alt = event->modifiers() & Qt::AltModifier;
    if (event->button() == Qt::RightButton) {
        m_drag = DragMode::Fly;
        m_camera.releaseAll();
        m_camera.setFast(event->modifiers() & Qt::ShiftModifier);
        m_flyClock.start();
        m_flyTimer.start();
    } else if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && alt)) {
        m_drag = DragMode::Orbit;
        m_camera.beginOrbit(orbitPivot());
    } else if (event->button() == Qt::LeftButton) {
        if (m_handles && m_handles->beginDrag(projection(), event->position()))
            m_drag = DragMode::Handles;
        else if (m_gizmo.beginDrag(projection(), event->position()))
            m_drag = DragMode::Gizmo;
        else
            pickAt(event->position());
        update();
    }
    event->accept();
}

void Viewport::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    const QPointF delta = pos - m_lastMouse;
    m_lastMouse = pos;
    switch (m_drag) {
    case DragMode::Fly:
        m_camera.look(float(delta.x()), float(delta.y()));
        update();
        break;
    case DragMode::Orbit:
        m_camera.orbit(float(delta.x()), float(delta.y()));
        update();
        break;
    case DragMode::Gizmo:
        m_gizmo.drag(projection(), pos);
        break; // the document change repaints
    case DragMode::Handles:
        m_handles->drag(projection(), pos);
        update();
        break;
    case DragMode::None:
        if (m_gizmo.setHoveredAxis(m_gizmo.hitTest(projection(), pos)))
            update();
        break;
    }
}

void Viewport::mouseReleaseEvent(QMouseEvent* event)
{
    const bool ends = (m_drag == DragMode::Fly && event->button() == Qt::RightButton) ||
                      (m_drag == DragMode::Orbit && (event->button() == Qt::MiddleButton ||
                                                     event->button() == Qt::LeftButton)) ||
                      ((m_drag == DragMode::Gizmo || m_drag == DragMode::Handles) && event->button() == Qt::LeftButton);
    if (ends)
        stopDrag();
}

void Viewport::stopDrag()
{
    if (m_drag == DragMode::Gizmo)
        m_gizmo.endDrag();
    if (m_drag == DragMode::Handles && m_handles)
        m_handles->endDrag();
    m_drag = DragMode::None;
    m_flyTimer.stop();
    m_camera.releaseAll();
    update();
}

void Viewport::wheelEvent(QWheelEvent* event)
{
    ensureCamera();
    const float steps = float(event->angleDelta().y()) / 120.0f;
    if (m_drag == DragMode::Fly)
        m_camera.scaleMoveSpeed(std::pow(1.2f, steps)); // as in fly-camera games
    else
        m_camera.dolly(steps);
    update();
    event->accept();
}

bool Viewport::handleFlyKey(QKeyEvent* event, bool pressed)
{
    if (event->key() == Qt::Key_Shift) {
        m_camera.setFast(pressed);
        return true;
    }
    CameraController::Direction d;
    switch (event->key()) {
    case Qt::Key_W:
        d = CameraController::Forward;
        break;
    case Qt::Key_S:
        d = CameraController::Backward;
        break;
    case Qt::Key_A:
        d = CameraController::Left;
        break;
    case Qt::Key_D:
        d = CameraController::Right;
        break;
    case Qt::Key_Space:
        d = CameraController::Up;
        break;
    case Qt::Key_C:
        d = CameraController::Down;
        break;
    default:
        return false;
    }
    if (!event->isAutoRepeat())
        m_camera.setHeld(d, pressed);
    return true;
}

void Viewport::keyPressEvent(QKeyEvent* event)
{
    if (m_drag == DragMode::Fly && handleFlyKey(event, true))
        return;
    // Plain keys only: Ctrl+E and friends belong to shortcuts.
    if (event->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier)) {
        QOpenGLWidget::keyPressEvent(event);
        return;
    }
    switch (event->key()) {
    case Qt::Key_W:
        m_gizmo.setMode(Gizmo::Mode::Translate);
        break;
    case Qt::Key_E:
        m_gizmo.setMode(Gizmo::Mode::Rotate);
        break;
    case Qt::Key_R:
        m_gizmo.setMode(Gizmo::Mode::Scale);
        break;
    case Qt::Key_F:
        frameSelection();
        break;
    default:
        QOpenGLWidget::keyPressEvent(event);
        return;
    }
    update();
}

void Viewport::keyReleaseEvent(QKeyEvent* event)
{
    if (m_drag == DragMode::Fly && handleFlyKey(event, false))
        return;
    QOpenGLWidget::keyReleaseEvent(event);
}

void Viewport::focusOutEvent(QFocusEvent* event)
{
    // Keys released while another widget has focus never arrive here: stop everything.
    if (m_drag != DragMode::None)
        stopDrag();
    QOpenGLWidget::focusOutEvent(event);
}

void Viewport::flyTick()
{
    float seconds = std::min(float(m_flyClock.restart()) / 1000.0f, 0.1f);
    if (m_camera.advance(seconds))
        update();
}

} // namespace lucent
