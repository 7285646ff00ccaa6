#include "VoxelGridDock.h"

#include "Renderer.h"
#include "Vec3Edit.h"
#include "Viewport.h"
#include "commands/CommandIds.h"
#include "commands/SetVoxelGridCommand.h"
#include "document/Document.h"
#include "passes/VoxelGridLayout.h"
#include "passes/VoxelizePass.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <bit>

namespace lucent {

namespace {
constexpr int kViewWidth = 320, kViewHeight = 200;
const char* const kOverlayOwner = "voxelGrid";
} // namespace

VoxelGridDock::VoxelGridDock(Viewport* viewport, Document* document, QWidget* parent)
    : QDockWidget(tr("Voxel Grid"), parent), m_viewport(viewport), m_document(document),
      m_handles(std::make_unique<VoxelBoundsHandles>(document))
{
    setObjectName(QStringLiteral("voxelGridDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    auto* form = new QFormLayout;
    layout->addLayout(form);

    m_resolution = new QSpinBox(body);
    m_resolution->setObjectName(QStringLiteral("voxelResolution"));
    m_resolution->setRange(VoxelGridSettings::kMinResolution, VoxelGridSettings::kMaxResolution);
    m_resolution->setSingleStep(8);
    m_resolution->setKeyboardTracking(false);
    m_resolution->setToolTip(tr("Voxels along the grid's longest side; the other sides get as many as their length needs"));
    form->addRow(tr("Resolution"), m_resolution);
    m_automatic = new QCheckBox(tr("Fit the scene's bounds"), body);
    m_automatic->setObjectName(QStringLiteral("voxelAutomaticBounds"));
    form->addRow(QString(), m_automatic);
    m_min = new Vec3Edit(QStringLiteral("voxelMin"), -1e6, 1e6, 0.1, 3, body);
    m_max = new Vec3Edit(QStringLiteral("voxelMax"), -1e6, 1e6, 0.1, 3, body);
    form->addRow(tr("Minimum"), m_min);
    form->addRow(tr("Maximum"), m_max);
    m_editInViewport = new QCheckBox(tr("Handles in the viewport (drag a face)"), body);
    m_editInViewport->setObjectName(QStringLiteral("voxelHandles"));
    m_editInViewport->setChecked(true);
    form->addRow(QString(), m_editInViewport);
    auto* fit = new QPushButton(tr("Set to the Scene's Bounds"), body);
    fit->setObjectName(QStringLiteral("voxelFitScene"));
    form->addRow(QString(), fit);
    m_follow = new QCheckBox(tr("Follow the camera (a box of this size around it)"), body);
    m_follow->setObjectName(QStringLiteral("voxelFollowCamera"));
    form->addRow(QString(), m_follow);
    m_anisotropic = new QCheckBox(tr("Anisotropic mips (less light through thin walls)"), body);
    m_anisotropic->setObjectName(QStringLiteral("voxelAnisotropic"));
    form->addRow(QString(), m_anisotropic);
    m_bounces = new QSpinBox(body);
    m_bounces->setObjectName(QStringLiteral("voxelBounces"));
    m_bounces->setRange(0, VoxelGridSettings::kMaxBounces);
    m_bounces->setKeyboardTracking(false);
    form->addRow(tr("Bounces in the voxels"), m_bounces);
    m_figures = new QLabel(body);
    m_figures->setObjectName(QStringLiteral("voxelFigures"));
    m_figures->setWordWrap(true);
    layout->addWidget(m_figures);

    auto* viewForm = new QFormLayout;
    layout->addLayout(viewForm);
    m_mode = new QComboBox(body);
    m_mode->setObjectName(QStringLiteral("voxelViewMode"));
    m_mode->addItems({tr("Ray marched from the camera"), tr("Slice")});
    viewForm->addRow(tr("View"), m_mode);
    m_channel = new QComboBox(body);
    m_channel->setObjectName(QStringLiteral("voxelChannel"));
    m_channel->addItems({tr("Radiance"), tr("Opacity")});
    viewForm->addRow(tr("Channel"), m_channel);
    m_level = new QSpinBox(body);
    m_level->setObjectName(QStringLiteral("voxelLevel"));
    m_level->setRange(0, 0);
    viewForm->addRow(tr("Mip level"), m_level);
    m_direction = new QComboBox(body);
    m_direction->setObjectName(QStringLiteral("voxelDirection"));
    m_direction->addItems({tr("+X"), tr("-X"), tr("+Y"), tr("-Y"), tr("+Z"), tr("-Z")});
    m_direction->setCurrentIndex(2);
    m_direction->setToolTip(tr("Anisotropic mips: the level as a cone travelling this way sees it"));
    viewForm->addRow(tr("Seen along"), m_direction);
    m_axis = new QComboBox(body);
    m_axis->setObjectName(QStringLiteral("voxelSliceAxis"));
    m_axis->addItems({tr("X"), tr("Y"), tr("Z")});
    m_axis->setCurrentIndex(1);
    viewForm->addRow(tr("Slice across"), m_axis);
    m_slice = new QSlider(Qt::Horizontal, body);
    m_slice->setObjectName(QStringLiteral("voxelSlice"));
    viewForm->addRow(tr("Slice"), m_slice);
    m_view = new QLabel(body);
    m_view->setObjectName(QStringLiteral("voxelView"));
    m_view->setMinimumSize(kViewWidth, kViewHeight);
    m_view->setAlignment(Qt::AlignCenter);
    layout->addWidget(m_view, 1);
    auto* refreshButton = new QPushButton(tr("Refresh"), body);
    layout->addWidget(refreshButton);
    setWidget(body);

    auto current = [this] { return m_document->scene().editor.render.voxels; };
    connect(m_resolution, &QSpinBox::valueChanged, this, [this, current](int v) {
        VoxelGridSettings g = current();
        g.resolution = v;
        pushGrid(g);
    });
    connect(m_automatic, &QCheckBox::toggled, this, [this, current](bool on) {
        VoxelGridSettings g = current();
        g.automaticBounds = on;
        pushGrid(g);
    });
    for (Vec3Edit* edit : {m_min, m_max})
        connect(edit, &Vec3Edit::edited, this, [this, current, edit](int component, double value, int interaction) {
            VoxelGridSettings g = current();
            if (g.automaticBounds) {
                // Start from the fitted box the fields show.
                g.min = m_min->value();
                g.max = m_max->value();
            }
            glm::vec3& p = edit == m_min ? g.min : g.max;
            p[component] = float(value);
            // An edited bound is an explicit box; a box inside out is refused.
            if (!(g.min[component] < g.max[component])) {
                syncFromDocument();
                return;
            }
            g.automaticBounds = false;
            pushGrid(g, interaction);
        });
    connect(fit, &QPushButton::clicked, this, [this, current] {
        const Renderer* r = m_viewport->renderer();
        if (!r)
            return;
        glm::vec3 lo, hi;
        r->scene().worldBounds(lo, hi);
        if (!glm::all(glm::lessThan(lo, hi)))
            return;
        VoxelGridSettings g = current();
        g.automaticBounds = false;
        g.min = lo;
        g.max = hi;
        pushGrid(g);
    });
    connect(m_follow, &QCheckBox::toggled, this, [this, current](bool on) {
        VoxelGridSettings g = current();
        if (on && g.automaticBounds) {
            // The box to carry around: the one the grid covers now.
            g.min = m_min->value();
            g.max = m_max->value();
            g.automaticBounds = false;
        }
        g.followCamera = on;
        pushGrid(g);
    });
    connect(m_anisotropic, &QCheckBox::toggled, this, [this, current](bool on) {
        VoxelGridSettings g = current();
        g.anisotropic = on;
        pushGrid(g);
    });
    connect(m_bounces, &QSpinBox::valueChanged, this, [this, current](int v) {
        VoxelGridSettings g = current();
        g.bounces = v;
        pushGrid(g);
    });
    connect(m_editInViewport, &QCheckBox::toggled, this, &VoxelGridDock::updateBoxLines);
    for (QComboBox* c : {m_mode, m_channel, m_direction, m_axis})
        connect(c, &QComboBox::currentIndexChanged, this, &VoxelGridDock::refresh);
    connect(m_level, &QSpinBox::valueChanged, this, &VoxelGridDock::refresh);
    connect(m_slice, &QSlider::valueChanged, this, &VoxelGridDock::refresh);
    connect(refreshButton, &QPushButton::clicked, this, &VoxelGridDock::refresh);

    connect(m_document, &Document::voxelGridChanged, this, [this] {
        syncFromDocument();
        updateBoxLines();
        scheduleRefresh();
    });
    connect(m_document, &Document::sceneReset, this, [this] {
        syncFromDocument();
        scheduleRefresh();
    });
    connect(m_document, &Document::changed, this, &VoxelGridDock::scheduleRefresh);
    syncFromDocument();
}

void VoxelGridDock::pushGrid(const VoxelGridSettings& grid, int interaction)
{
    if (grid == m_document->scene().editor.render.voxels)
        return;
    m_document->undoStack()->push(new SetVoxelGridCommand(m_document, grid, interaction));
}

void VoxelGridDock::syncFromDocument()
{
    const VoxelGridSettings& g = m_document->scene().editor.render.voxels;
    const QSignalBlocker b1(m_resolution), b2(m_automatic), b3(m_anisotropic), b4(m_bounces), b5(m_follow);
    m_follow->setChecked(g.followCamera);
    m_resolution->setValue(g.resolution);
    m_automatic->setChecked(g.automaticBounds);
    // Fitted bounds show the box the grid covers now; editing one makes the box explicit.
    glm::vec3 lo = g.min, hi = g.max;
    if (g.automaticBounds)
        if (const Renderer* r = m_viewport->renderer()) {
            glm::vec3 sceneMin, sceneMax;
            r->scene().worldBounds(sceneMin, sceneMax);
            const VoxelGridLayout layout = VoxelGridLayout::compute(g, sceneMin, sceneMax);
            if (!layout.empty()) {
                lo = layout.min;
                hi = layout.max;
            }
        }
    m_min->setValueQuietly(lo);
    m_max->setValueQuietly(hi);
    m_anisotropic->setChecked(g.anisotropic);
    m_bounces->setValue(g.bounces);
}

QString VoxelGridDock::figures() const { return m_figures->text(); }

void VoxelGridDock::scheduleRefresh()
{
    if (!isVisible() || m_refreshPending)
        return;
    // After the viewport's next frame, which voxelizes what changed.
    m_refreshPending = true;
    QTimer::singleShot(250, this, [this] {
        m_refreshPending = false;
        refresh();
    });
}

void VoxelGridDock::refresh()
{
    syncFromDocument();
    const Renderer* r = m_viewport->renderer();
    const bool vxgi = r && r->settings().vxgi;
    const VoxelGridLayout* layout = r ? &r->voxelLayout() : nullptr;
    updateBoxLines();
    if (!vxgi || !layout || layout->empty()) {
        m_image = QImage();
        m_view->setPixmap(QPixmap());
        m_figures->setText(vxgi ? tr("Not voxelized yet.")
                                : tr("Global illumination is off: View > Global Illumination (Ctrl+Shift+G) voxelizes the scene."));
        return;
    }
    const glm::ivec3 n = layout->size;
    const int levels = int(std::bit_width(unsigned(std::max({n.x, n.y, n.z}))));
    {
        const QSignalBlocker b(m_level);
        m_level->setRange(0, levels - 1);
    }
    const int level = m_level->value();
    m_direction->setEnabled(layout->anisotropic && level > 0);
    const bool slice = m_mode->currentIndex() == 1;
    m_axis->setEnabled(slice);
    m_slice->setEnabled(slice);

    // Level 0 (tens of MiB) is read back for the occupancy figure only when the grid was
    // voxelized again since the last read, or when it is the level shown.
    const std::uint64_t generation = r->voxels().generation();
    VoxelLevel base;
    if (level == 0 || generation != m_occupancyGeneration) {
        base = m_viewport->readVoxelLevel(0);
        m_occupancy = base.occupancy();
        m_occupancyGeneration = generation;
    }
    const VoxelLevel shown = level == 0 ? std::move(base) : m_viewport->readVoxelLevel(level, m_direction->currentIndex());
    const VoxelChannel channel = m_channel->currentIndex() == 1 ? VoxelChannel::Opacity : VoxelChannel::Radiance;
    if (slice) {
        const int axis = m_axis->currentIndex();
        {
            const QSignalBlocker b(m_slice);
            m_slice->setRange(0, std::max(shown.size[axis] - 1, 0));
        }
        m_image = VoxelGridImage::slice(shown, axis, m_slice->value(), channel);
    } else {
        const int w = std::max(m_view->width(), 64), h = std::max(m_view->height(), 64);
        m_image = VoxelGridImage::rayMarch(shown, m_viewport->cameraController().camera(), std::min(w, 640),
                                           std::min(h, 480), channel, r->settings().exposure);
    }
    m_view->setPixmap(QPixmap::fromImage(m_image.scaled(m_view->size(), Qt::KeepAspectRatio,
                                                        slice ? Qt::FastTransformation : Qt::SmoothTransformation)));
    m_figures->setText(tr("%1 x %2 x %3 voxels of %4 · %5 MiB on the GPU · %6% occupied · level %7: %8 x %9 x %10")
                           .arg(n.x).arg(n.y).arg(n.z)
                           .arg(double(layout->voxelSize), 0, 'g', 3)
                           .arg(double(layout->gpuBytes()) / (1024.0 * 1024.0), 0, 'f', 1)
                           .arg(100.0 * m_occupancy, 0, 'f', 2)
                           .arg(level).arg(shown.size.x).arg(shown.size.y).arg(shown.size.z));
}

void VoxelGridDock::updateBoxLines()
{
    const Renderer* r = m_viewport->renderer();
    if (!isVisible() || !r) {
        m_viewport->setOverlayLines(QString::fromLatin1(kOverlayOwner), {});
        m_viewport->setHandles(nullptr);
        return;
    }
    // The box the grid covers now (as the renderer will lay it out), whether or not VXGI is on.
    glm::vec3 lo, hi;
    r->scene().worldBounds(lo, hi);
    const VoxelGridLayout g = VoxelGridLayout::compute(m_document->scene().editor.render.voxels, lo, hi,
                                                       m_viewport->cameraController().camera().position());
    std::vector<OverlayVertex> lines;
    if (!g.empty()) {
        const glm::vec4 colour(0.3f, 0.85f, 1.0f, 1.0f);
        auto corner = [&](int i) { return glm::vec3(i & 1 ? g.max.x : g.min.x, i & 2 ? g.max.y : g.min.y, i & 4 ? g.max.z : g.min.z); };
        for (int i = 0; i < 8; ++i)
            for (int bit : {1, 2, 4})
                if (!(i & bit)) {
                    lines.push_back({corner(i), colour});
                    lines.push_back({corner(i | bit), colour});
                }
    }
    m_viewport->setOverlayLines(QString::fromLatin1(kOverlayOwner), std::move(lines));
    if (!g.empty())
        m_handles->setBox(g.min, g.max);
    m_viewport->setHandles(!g.empty() && m_editInViewport->isChecked() ? m_handles.get() : nullptr);
}

VoxelGridDock::~VoxelGridDock()
{
    // The viewport may outlive the dock: it must not keep the handles (and may be gone already).
    if (m_viewport)
        m_viewport->setHandles(nullptr);
}

void VoxelGridDock::showEvent(QShowEvent* event)
{
    QDockWidget::showEvent(event);
    scheduleRefresh();
}

void VoxelGridDock::hideEvent(QHideEvent* event)
{
    QDockWidget::hideEvent(event);
    if (!m_viewport)
        return;
    m_viewport->setOverlayLines(QString::fromLatin1(kOverlayOwner), {});
    m_viewport->setHandles(nullptr);
}

} // namespace lucent
