#include "PathTraceDock.h"

#include "HeatLegend.h"
#include "PathTraceImageView.h"
#include "Viewport.h"
#include "denoise/Denoiser.h"
#include "document/Document.h"
#include "document/RenderSceneBuilder.h"
#include "scene/AtmosphereSky.h"

#include "ImageFile.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace lucent {

namespace {
/// What a changed camera must differ by to restart: any real move, not float noise.
bool sameCamera(const RenderCamera& a, const RenderCamera& b)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(a.view[c][r] - b.view[c][r]) > 1e-6f * (1.0f + std::abs(a.view[c][r])))
                return false;
    return a.yfov == b.yfov && a.orthographic == b.orthographic && a.ymag == b.ymag && a.znear == b.znear;
}

constexpr const char* kBackendKey = "pathTrace/backend";
constexpr const char* kSortRaysKey = "pathTrace/sortRays";
constexpr int kGpuIndex = 1; // in the backend selector

DenoiseImage toDenoiseImage(const std::vector<float>& rgb, int w, int h)
{
    DenoiseImage img(w, h);
    std::copy(rgb.begin(), rgb.begin() + std::min(rgb.size(), img.rgb.size()), img.rgb.begin());
    return img;
}
} // namespace

PathTraceDock::PathTraceDock(Viewport* viewport, Document* document, QWidget* parent)
    : QDockWidget(tr("Path Tracing"), parent), m_viewport(viewport), m_document(document)
{
    setObjectName(QStringLiteral("pathTraceDock"));
    m_pool.setMaxThreadCount(1);
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* controls = new QHBoxLayout;
    m_run = new QToolButton(body);
    m_run->setObjectName(QStringLiteral("pathTraceRun"));
    m_run->setCheckable(true);
    m_run->setChecked(true);
    m_run->setText(tr("Pause"));
    m_run->setToolTip(tr("Pause or resume tracing"));
    m_restart = new QPushButton(tr("Restart"), body);
    m_restart->setObjectName(QStringLiteral("pathTraceRestart"));
    m_target = new QSpinBox(body);
    m_target->setObjectName(QStringLiteral("pathTraceTarget"));
    m_target->setRange(0, 1 << 20);
    m_target->setValue(1024);
    m_target->setSpecialValueText(tr("no limit"));
    m_target->setSuffix(tr(" spp"));
    m_target->setToolTip(tr("Stop after this many samples per pixel"));
    m_timeLimit = new QDoubleSpinBox(body);
    m_timeLimit->setObjectName(QStringLiteral("pathTraceTimeLimit"));
    m_timeLimit->setRange(0.0, 24 * 3600.0);
    m_timeLimit->setDecimals(0);
    m_timeLimit->setSpecialValueText(tr("no time limit"));
    m_timeLimit->setSuffix(tr(" s"));
    m_viewBox = new QComboBox(body);
    m_viewBox->setObjectName(QStringLiteral("pathTraceView"));
    m_viewBox->addItems({tr("Beauty"), tr("Albedo"), tr("Normal"), tr("Depth"), tr("Traversal heat")});
    m_viewBox->setItemData(int(PathTraceLayer::Heat),
                           tr("BVH nodes each camera ray enters, averaged over its samples (choosing this "
                              "restarts a trace that did not count them)"),
                           Qt::ToolTipRole);
    m_backendBox = new QComboBox(body);
    m_backendBox->setObjectName(QStringLiteral("pathTraceBackend"));
    m_backendBox->addItems({tr("CPU"), tr("GPU")});
    m_wantGpu = QSettings().value(QLatin1String(kBackendKey)).toString() == QLatin1String("gpu");
    m_sortRays = new QCheckBox(tr("Sort rays"), body);
    m_sortRays->setObjectName(QStringLiteral("pathTraceSortRays"));
    m_sortRays->setToolTip(tr("GPU: order the live paths by where their next ray starts and goes between "
                              "bounces, so that neighbouring threads walk the same BVH nodes. The image "
                              "is the same; whether it is faster depends on the GPU"));
    m_sortRays->setChecked(QSettings().value(QLatin1String(kSortRaysKey), false).toBool());
    m_denoise = new QCheckBox(tr("Denoise"), body);
    m_denoise->setObjectName(QStringLiteral("pathTraceDenoise"));
    m_save = new QPushButton(tr("Save..."), body);
    m_save->setObjectName(QStringLiteral("pathTraceSave"));
    for (QWidget* w : std::initializer_list<QWidget*>{m_run, m_restart, m_target, m_timeLimit, m_backendBox, m_sortRays,
                                                      m_viewBox, m_denoise, m_save})
        controls->addWidget(w);
    controls->addStretch(1);
    layout->addLayout(controls);
    m_image = new PathTraceImageView(body);
    layout->addWidget(m_image, 1);
    auto* bottom = new QHBoxLayout;
    m_status = new QLabel(body);
    m_status->setObjectName(QStringLiteral("pathTraceStatus"));
    bottom->addWidget(m_status, 1);
    m_legend = new HeatLegend(body);
    m_legend->setObjectName(QStringLiteral("pathTraceHeatLegend"));
    m_legend->hide();
    bottom->addWidget(m_legend);
    layout->addLayout(bottom);
    setWidget(body);
    updateBackendChoice();

    m_session.setTargetSamples(m_target->value());
    m_restartTimer.setSingleShot(true);
    m_restartTimer.setInterval(120); // a drag or a typed number restarts once, when it settles
    connect(&m_restartTimer, &QTimer::timeout, this, &PathTraceDock::startNow);
    m_cameraTimer.setInterval(100);
    connect(&m_cameraTimer, &QTimer::timeout, this, &PathTraceDock::pollCamera);

    connect(m_run, &QToolButton::toggled, this, [this](bool on) { setRunning(on); });
    connect(m_restart, &QPushButton::clicked, this, &PathTraceDock::restart);
    connect(m_target, &QSpinBox::valueChanged, this, [this](int v) {
        m_session.setTargetSamples(v);
        if (m_finished && (v == 0 || v > m_frame.samples)) { // asked for more: carry on
            m_finished = false;
            m_session.setPaused(!isRunning() || !isVisible());
        }
    });
    connect(m_timeLimit, &QDoubleSpinBox::valueChanged, this, [this](double v) { m_session.setTimeLimit(v); });
    connect(m_viewBox, &QComboBox::currentIndexChanged, this, [this] {
        if (currentLayer() == PathTraceLayer::Heat && !m_tracedHeat && m_tracedCamera)
            startNow(); // the heat is counted from the start of a trace
        refreshDisplay();
        m_status->setText(statusText());
    });
    connect(m_backendBox, &QComboBox::activated, this, [this](int index) {
        setBackend(index == kGpuIndex ? PathTraceBackend::Gpu : PathTraceBackend::Cpu);
    });
    connect(&m_session, &PathTraceSession::gpuProbed, this, &PathTraceDock::onGpuProbed);
    connect(m_sortRays, &QCheckBox::toggled, this, [this](bool on) {
        QSettings().setValue(QLatin1String(kSortRaysKey), on);
        if (m_tracedCamera && m_tracedBackend == PathTraceBackend::Gpu && on != m_tracedSortRays)
            startNow();
    });
    connect(m_denoise, &QCheckBox::toggled, this, [this] {
        requestDenoise();
        refreshDisplay();
    });
    connect(m_save, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Path-Traced Image"), QStringLiteral("pathtrace.exr"),
                                                          tr("OpenEXR (*.exr);;PNG (*.png)"));
        if (path.isEmpty())
            return;
        const QString error = saveImage(path);
        m_status->setText(error.isEmpty() ? tr("Saved %1").arg(QFileInfo(path).fileName()) : error);
    });
    connect(&m_session, &PathTraceSession::frameReady, this, &PathTraceDock::onFrame);
    connect(&m_session, &PathTraceSession::finished, this, [this] {
        m_finished = true;
        m_status->setText(statusText());
    });
    connect(&m_session, &PathTraceSession::failed, this, &PathTraceDock::onFailed);
    // Any edit that changes what is drawn changes what is traced.
    connect(document, &Document::changed, this, [this](ChangeFlags what) {
        if (RenderSceneBuilder::renderChanges(what) != 0)
            scheduleRestart();
    });
    connect(document, &Document::sceneReset, this, &PathTraceDock::scheduleRestart);
    // Exposure and the tonemapper change only how the samples are shown: no restart. The
    // atmosphere changes the environment: a restart.
    connect(document, &Document::renderSettingsChanged, this, [this] {
        if (m_tracedCamera && m_document->scene().editor.render.atmosphere != m_tracedAtmosphere)
            scheduleRestart();
        refreshDisplay();
    });
}

PathTraceDock::~PathTraceDock()
{
    m_pool.waitForDone();
}

void PathTraceDock::setRunning(bool run)
{
    if (m_run->isChecked() != run)
        m_run->setChecked(run); // comes back here through toggled
    m_run->setText(run ? tr("Pause") : tr("Resume"));
    if (run && !m_tracedCamera && isVisible())
        startNow();
    else
        m_session.setPaused(!run || !isVisible());
    m_status->setText(statusText());
}

bool PathTraceDock::isRunning() const { return m_run->isChecked(); }

void PathTraceDock::restart() { startNow(); }

void PathTraceDock::setTargetSamples(int samples) { m_target->setValue(samples); }

void PathTraceDock::setView(PathTraceLayer layer) { m_viewBox->setCurrentIndex(int(layer)); }

void PathTraceDock::setDenoise(bool on) { m_denoise->setChecked(on); }

void PathTraceDock::setSortRays(bool on) { m_sortRays->setChecked(on); }

bool PathTraceDock::sortRays() const { return m_sortRays->isChecked(); }

bool PathTraceDock::sortRaysOffered() const { return !m_sortRays->isHidden(); }

void PathTraceDock::setBackend(PathTraceBackend backend)
{
    const bool gpu = backend == PathTraceBackend::Gpu;
    if (gpu != m_wantGpu) {
        m_wantGpu = gpu;
        QSettings().setValue(QLatin1String(kBackendKey), gpu ? QStringLiteral("gpu") : QStringLiteral("cpu"));
    }
    updateBackendChoice();
    const PathTraceBackend now = m_wantGpu && m_gpuState == GpuState::Available ? PathTraceBackend::Gpu
                                                                                : PathTraceBackend::Cpu;
    // Another backend starts over: the two films' samples are not added together.
    // While the GPU is being checked, startNow() waits for the answer.
    if (m_tracedCamera && (now != m_tracedBackend || (m_wantGpu && m_gpuState == GpuState::Probing)))
        startNow();
}

bool PathTraceDock::gpuChoiceEnabled() const
{
    const auto* model = qobject_cast<const QStandardItemModel*>(m_backendBox->model());
    return model && model->item(kGpuIndex)->isEnabled();
}

QString PathTraceDock::gpuChoiceToolTip() const
{
    return m_backendBox->itemData(kGpuIndex, Qt::ToolTipRole).toString();
}

void PathTraceDock::updateBackendChoice()
{
    auto* model = qobject_cast<QStandardItemModel*>(m_backendBox->model());
    QString tip;
    switch (m_gpuState) {
    case GpuState::Unknown:
    case GpuState::Probing:
        tip = tr("Checking for a GPU...");
        break;
    case GpuState::Available:
        tip = tr("Trace on the GPU (OpenGL 4.5 compute): %1").arg(m_gpuDetail);
        break;
    case GpuState::Missing:
        tip = tr("The GPU cannot trace: %1").arg(m_gpuDetail);
        break;
    }
    if (model)
        model->item(kGpuIndex)->setEnabled(m_gpuState == GpuState::Available);
    m_backendBox->setItemData(kGpuIndex, tip, Qt::ToolTipRole);
    m_backendBox->setItemData(0, tr("Trace on the CPU, on all cores"), Qt::ToolTipRole);
    m_backendBox->setToolTip(m_gpuState == GpuState::Missing ? tip : tr("Where the path tracer runs"));
    const QSignalBlocker block(m_backendBox);
    m_backendBox->setCurrentIndex(m_wantGpu && m_gpuState == GpuState::Available ? kGpuIndex : 0);
    m_sortRays->setVisible(m_backendBox->currentIndex() == kGpuIndex); // the CPU tracer does not sort
}

void PathTraceDock::onGpuProbed(bool available, const QString& detail)
{
    if (m_gpuState == GpuState::Missing)
        return; // a failed GPU trace already ruled it out
    m_gpuState = available ? GpuState::Available : GpuState::Missing;
    m_gpuDetail = detail;
    updateBackendChoice();
    if (m_startAfterProbe) {
        m_startAfterProbe = false;
        startNow();
    }
}

void PathTraceDock::onFailed(const QString& message)
{
    if (m_tracedBackend == PathTraceBackend::Gpu) {
        // The GPU could not trace this (a kernel did not compile, memory ran out): offered no
        // more this session, and the CPU takes over.
        m_gpuState = GpuState::Missing;
        m_gpuDetail = message;
        updateBackendChoice();
        startNow();
        return;
    }
    m_image->setMessage(tr("Path tracing failed: %1").arg(message));
}

PathTraceLayer PathTraceDock::currentLayer() const { return PathTraceLayer(std::max(0, m_viewBox->currentIndex())); }

void PathTraceDock::setMaxWidth(int pixels)
{
    m_maxWidth = pixels;
    scheduleRestart();
}

QSize PathTraceDock::traceSize() const
{
    // The viewport's view exactly: its aspect ratio, as large as fits the image area.
    QSize area = m_image->size() * m_image->devicePixelRatioF();
    if (area.width() < 16 || area.height() < 16)
        area = QSize(320, 240);
    QSize size = m_viewport->width() > 0 && m_viewport->height() > 0 ? m_viewport->size() : QSize(4, 3);
    size.scale(area, Qt::KeepAspectRatio);
    size = size.expandedTo(QSize(1, 1));
    if (m_maxWidth > 0 && size.width() > m_maxWidth)
        size = QSize(m_maxWidth, std::max(1, size.height() * m_maxWidth / size.width()));
    return size;
}

void PathTraceDock::showEvent(QShowEvent* event)
{
    QDockWidget::showEvent(event);
    m_cameraTimer.start();
    if (m_gpuState == GpuState::Unknown) {
        m_gpuState = GpuState::Probing;
        m_session.probeGpu();
    }
    if (isRunning())
        m_tracedCamera ? m_session.setPaused(false) : scheduleRestart();
}

void PathTraceDock::hideEvent(QHideEvent* event)
{
    QDockWidget::hideEvent(event);
    m_cameraTimer.stop();
    m_session.setPaused(true); // nobody watches: the cores go back to the editor
}

void PathTraceDock::scheduleRestart()
{
    if (isVisible())
        m_restartTimer.start();
    else
        m_tracedCamera.reset(); // traced afresh when shown again
}

void PathTraceDock::startNow()
{
    m_restartTimer.stop();
    if (m_wantGpu && (m_gpuState == GpuState::Unknown || m_gpuState == GpuState::Probing)) {
        // Started when the probe answers: on the GPU if it can, so no CPU trace is thrown away.
        m_startAfterProbe = true;
        if (m_gpuState == GpuState::Unknown) {
            m_gpuState = GpuState::Probing;
            m_session.probeGpu();
        }
        m_status->setText(tr("Checking for a GPU..."));
        return;
    }
    const RenderCamera camera = m_viewport->cameraController().camera();
    const QSize size = traceSize();
    // The scene as the viewport draws it (posed); the session keeps its own copy.
    RenderScene scene = m_viewport->renderScene();
    PathTraceSettings settings;
    settings.traversalHeat = currentLayer() == PathTraceLayer::Heat;
    m_tracedHeat = settings.traversalHeat;
    // With the atmosphere on, its sky (the one the viewport draws) is the environment.
    m_tracedAtmosphere = m_document && m_document->scene().editor.render.atmosphere;
    if (m_tracedAtmosphere)
        settings.environmentMap = AtmosphereSky::environment(scene);
    m_tracedBackend = m_wantGpu && m_gpuState == GpuState::Available ? PathTraceBackend::Gpu : PathTraceBackend::Cpu;
    settings.sortRays = m_tracedBackend == PathTraceBackend::Gpu && m_sortRays->isChecked();
    m_tracedSortRays = settings.sortRays;
    m_tracedCamera = m_polledCamera = camera;
    m_tracedSize = m_polledSize = size;
    m_finished = false;
    m_denoised.clear();
    m_denoisedSamples = -1;
    m_session.setPaused(!isRunning() || !isVisible());
    m_session.start(std::move(scene), camera, size.width(), size.height(), settings, m_tracedBackend);
    m_image->setMessage(QString());
    m_status->setText(tr("Preparing the scene..."));
}

void PathTraceDock::pollCamera()
{
    if (!m_tracedCamera || !isRunning())
        return;
    const RenderCamera now = m_viewport->cameraController().camera();
    // While the camera moves, each poll pushes the restart back; once it rests, it fires.
    const QSize size = traceSize(); // the viewport's shape changes the view too
    if (!m_polledCamera || !sameCamera(now, *m_polledCamera) || size != m_polledSize) {
        m_polledCamera = now;
        m_polledSize = size;
        if (!sameCamera(now, *m_tracedCamera) || size != m_tracedSize)
            scheduleRestart();
    }
}

void PathTraceDock::onFrame()
{
    m_frame = m_session.latestFrame();
    requestDenoise();
    refreshDisplay();
    m_status->setText(statusText());
}

QString PathTraceDock::statusText() const
{
    if (m_frame.samples == 0)
        return isRunning() ? tr("Tracing...") : tr("Paused");
    QString text = tr("%1: %2 spp, %3 spp/s, %4 s")
                       .arg(m_frame.backend == PathTraceBackend::Gpu ? tr("GPU") : tr("CPU"))
                       .arg(m_frame.samples)
                       .arg(m_frame.samplesPerSecond, 0, 'f', 2)
                       .arg(m_frame.seconds, 0, 'f', 1);
    if (m_frame.megaRaysPerSecond > 0.0) // the GPU does not count its rays
        text += tr(", %1 Mrays/s").arg(m_frame.megaRaysPerSecond, 0, 'f', 2);
    if (m_finished)
        text += tr(" (done)");
    else if (!isRunning())
        text += tr(" (paused)");
    if (m_denoise->isChecked() && !m_denoiseMethod.isEmpty())
        text += tr("; denoised with %1").arg(m_denoiseMethod);
    if (currentLayer() == PathTraceLayer::Heat && !m_frame.heat.empty()) {
        double nodes = 0.0, triangles = 0.0;
        for (std::size_t i = 0; i + 1 < m_frame.heat.size(); i += 2) {
            nodes += m_frame.heat[i];
            triangles += m_frame.heat[i + 1];
        }
        const double pixels = double(m_frame.heat.size() / 2);
        text += tr("; heat: mean %1 nodes, %2 triangles per camera ray, ramp to %3 nodes")
                    .arg(nodes / pixels, 0, 'f', 1)
                    .arg(triangles / pixels, 0, 'f', 1)
                    .arg(double(pathTraceHeatScale(m_frame.heat)), 0, 'f', 0);
    }
    return text;
}

void PathTraceDock::requestDenoise()
{
    if (!m_denoise->isChecked() || m_denoiseBusy || m_frame.samples == 0)
        return;
    if (m_denoisedGeneration == m_frame.generation && m_denoisedSamples == m_frame.samples)
        return;
    // One denoise at a time, on our own thread; the newest frame is taken when it is done.
    m_denoiseBusy = true;
    const PathTraceFrame frame = m_frame;
    m_pool.start([this, frame] {
        // Made once, on the pool's one thread (looking for OIDN loads a library or searches PATH).
        if (!m_denoiser)
            m_denoiser = std::make_unique<Denoiser>();
        DenoiseResult result = m_denoiser->denoise(toDenoiseImage(frame.radiance, frame.width, frame.height),
                                                toDenoiseImage(frame.albedo, frame.width, frame.height),
                                                toDenoiseImage(frame.normal, frame.width, frame.height),
                                                toDenoiseImage(frame.emission, frame.width, frame.height),
                                                frame.luminanceVariance);
        QMetaObject::invokeMethod(
            this,
            [this, frame, image = std::move(result.image.rgb), method = QString::fromStdString(result.method)] {
                m_denoiseBusy = false;
                if (frame.generation == m_frame.generation) {
                    m_denoised = image;
                    m_denoisedSamples = frame.samples;
                    m_denoisedGeneration = frame.generation;
                    m_denoiseMethod = method;
                    refreshDisplay();
                }
                requestDenoise(); // newer samples arrived meanwhile
            },
            Qt::QueuedConnection);
    });
}

void PathTraceDock::refreshDisplay()
{
    updateLegend();
    if (m_frame.samples == 0)
        return;
    const PathTraceLayer layer = currentLayer();
    if (layer == PathTraceLayer::Heat && m_frame.heat.empty()) {
        m_image->setMessage(tr("Counting the traversal heat..."));
        return; // the restarted trace's first frame brings it
    }
    m_image->setMessage(QString());
    const bool denoised = layer == PathTraceLayer::Radiance && m_denoise->isChecked() && !m_denoised.empty();
    const std::vector<float>& data = layer == PathTraceLayer::Albedo ? m_frame.albedo
                                   : layer == PathTraceLayer::Normal ? m_frame.normal
                                   : layer == PathTraceLayer::Depth  ? m_frame.depth
                                   : layer == PathTraceLayer::Heat   ? m_frame.heat
                                   : denoised                        ? m_denoised
                                                                     : m_frame.radiance;
    // The viewport's display transform, so both docks show one image the same way.
    const RenderSettings& rs = m_document->scene().editor.render;
    m_displayed = pathTraceDisplayImage(data, m_frame.width, m_frame.height, layer, rs.exposure, rs.tonemapper);
    m_image->setImage(m_displayed);
    emit imageUpdated();
}

void PathTraceDock::updateLegend()
{
    const bool heat = currentLayer() == PathTraceLayer::Heat && !m_frame.heat.empty();
    m_legend->setVisible(heat);
    if (heat)
        m_legend->setScale(pathTraceHeatScale(m_frame.heat));
}

QString PathTraceDock::saveImage(const QString& path) const
{
    if (m_frame.samples == 0)
        return tr("Nothing traced yet.");
    try {
        if (path.endsWith(QStringLiteral(".exr"), Qt::CaseInsensitive)) {
            const bool denoised = m_denoise->isChecked() && !m_denoised.empty();
            const std::vector<float>& rgb = denoised ? m_denoised : m_frame.radiance;
            // writeLinearImage takes RGBA rows bottom-up.
            const int w = m_frame.width, h = m_frame.height;
            std::vector<float> rgba(std::size_t(w) * std::size_t(h) * 4);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const std::size_t from = (std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3;
                    const std::size_t to = (std::size_t(h - 1 - y) * std::size_t(w) + std::size_t(x)) * 4;
                    rgba[to] = rgb[from];
                    rgba[to + 1] = rgb[from + 1];
                    rgba[to + 2] = rgb[from + 2];
                    rgba[to + 3] = 1.0f;
                }
            writeLinearImage(path.toStdString(), w, h, rgba);
            return {};
        }
        if (!m_displayed.save(path))
            return tr("Could not write %1.").arg(path);
        return {};
    } catch (const std::exception& e) {
        return tr("Could not write %1: %2").arg(path, QString::fromUtf8(e.what()));
    }
}

} // namespace lucent
