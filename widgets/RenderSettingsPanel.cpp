#include "RenderSettingsPanel.h"

#include "SessionSpinBox.h"
#include "commands/SetRenderSettingsCommand.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace lucent {

RenderSettingsPanel::RenderSettingsPanel(Document* document, QWidget* parent)
    : QWidget(parent), m_document(document)
{
    auto* column = new QVBoxLayout(this);

    QGroupBox* image = addGroup(tr("Image"));
    auto* imageForm = static_cast<QFormLayout*>(image->layout());
    SessionSpinBox* exposure =
        addNumber(imageForm, tr("Exposure"), QStringLiteral("renderExposure"), &RenderSettings::exposure, 0.001, 10000.0, 0.1);
    exposure->setToolTip(tr("Scene radiance is multiplied by this before the tonemapper"));
    auto* tonemapper = new QComboBox(image);
    tonemapper->setObjectName(QStringLiteral("renderTonemapper"));
    tonemapper->addItem(tr("ACES"), int(Tonemapper::Aces));
    tonemapper->addItem(tr("AgX"), int(Tonemapper::Agx));
    tonemapper->setToolTip(tr("ACES: contrasty and saturated; AgX: bright saturated light turns white as on film"));
    imageForm->addRow(tr("Tonemapper"), tonemapper);
    guardWheel(tonemapper);
    connect(tonemapper, &QComboBox::currentIndexChanged, this, [this, tonemapper](int index) {
        const auto t = Tonemapper(tonemapper->itemData(index).toInt());
        change([t](RenderSettings& s) { s.tonemapper = t; });
    });
    m_refreshers.push_back([tonemapper](const RenderSettings& s) {
        const QSignalBlocker block(tonemapper);
        tonemapper->setCurrentIndex(tonemapper->findData(int(s.tonemapper)));
    });
    addCheck(imageForm, tr("Temporal anti-aliasing (TAA)"), QStringLiteral("renderTaa"), &RenderSettings::taa);
    addRenderScale(imageForm);
    column->addWidget(image);

    QGroupBox* shadows = addSection(tr("Shadows"), QStringLiteral("renderShadows"), &RenderSettings::shadows);
    auto* shadowForm = static_cast<QFormLayout*>(shadows->layout());
    addCheck(shadowForm, tr("Ray-traced (exact, through the scene BVH)"), QStringLiteral("renderRayTracedShadows"),
             &RenderSettings::rayTracedShadows);
    auto* mapSize = new QComboBox(shadows);
    mapSize->setObjectName(QStringLiteral("renderShadowMapSize"));
    for (int size = 256; size <= 8192; size *= 2)
        mapSize->addItem(QStringLiteral("%1 x %1").arg(size), size);
    mapSize->setToolTip(tr("Texels per side of the sun's shadow map (point and spot lights: a quarter); "
                           "used without ray-traced shadows, and by VXGI's light injection"));
    shadowForm->addRow(tr("Shadow map"), mapSize);
    guardWheel(mapSize);
    connect(mapSize, &QComboBox::currentIndexChanged, this, [this, mapSize](int index) {
        const int size = mapSize->itemData(index).toInt();
        change([size](RenderSettings& s) { s.shadowMapSize = size; });
    });
    m_refreshers.push_back([mapSize](const RenderSettings& s) {
        const QSignalBlocker block(mapSize);
        mapSize->setCurrentIndex(mapSize->findData(s.shadowMapSize));
        // The renderer draws maps only where something reads them (see Renderer::render).
        mapSize->setEnabled(s.shadows && (!s.rayTracedShadows || s.vxgi));
    });
    column->addWidget(shadows);

    QGroupBox* vxgi = addSection(tr("Global illumination (VXGI)"), QStringLiteral("renderVxgi"), &RenderSettings::vxgi);
    auto* vxgiForm = static_cast<QFormLayout*>(vxgi->layout());
    addInteger(vxgiForm, tr("Cone trace scale"), QStringLiteral("renderConeTraceScale"), &RenderSettings::coneTraceScale, 1, 4)
        ->setToolTip(tr("Pixels per cone-traced pixel along each axis: 2 traces a quarter of them"));
    addInteger(vxgiForm, tr("Temporal frames"), QStringLiteral("renderConeTemporalFrames"),
               &RenderSettings::coneTemporalFrames, 1, RenderSettings::kMaxConeFrames)
        ->setToolTip(tr("Frames of jittered cones averaged per pixel (1: no accumulation)"));
    auto* gridHint = new QLabel(tr("The voxel grid: View > Voxel Grid (Ctrl+Shift+V)."), vxgi);
    gridHint->setWordWrap(true);
    vxgiForm->addRow(gridHint);
    column->addWidget(vxgi);

    QGroupBox* bloom = addSection(tr("Bloom"), QStringLiteral("renderBloom"), &RenderSettings::bloom);
    auto* bloomForm = static_cast<QFormLayout*>(bloom->layout());
    addNumber(bloomForm, tr("Threshold"), QStringLiteral("renderBloomThreshold"), &RenderSettings::bloomThreshold, 0.0,
              10000.0, 0.1)
        ->setToolTip(tr("Linear radiance (before exposure) above which light spreads"));
    addNumber(bloomForm, tr("Strength"), QStringLiteral("renderBloomStrength"), &RenderSettings::bloomStrength, 0.0,
              100.0, 0.05);
    column->addWidget(bloom);

    QGroupBox* ssao = addSection(tr("Ambient occlusion (SSAO)"), QStringLiteral("renderSsao"), &RenderSettings::ssao);
    auto* ssaoForm = static_cast<QFormLayout*>(ssao->layout());
    addNumber(ssaoForm, tr("Radius"), QStringLiteral("renderSsaoRadius"), &RenderSettings::ssaoRadius, 0.001, 1000.0, 0.05)
        ->setToolTip(tr("How far around each pixel occluders count, in world units"));
    addNumber(ssaoForm, tr("Intensity"), QStringLiteral("renderSsaoIntensity"), &RenderSettings::ssaoIntensity, 0.0,
              5.0, 0.1)
        ->setToolTip(tr("0 leaves the ambient light unchanged, 1 applies the occlusion fully"));
    column->addWidget(ssao);

    QGroupBox* ssr = addSection(tr("Reflections (SSR)"), QStringLiteral("renderSsr"), &RenderSettings::ssr);
    auto* ssrForm = static_cast<QFormLayout*>(ssr->layout());
    addNumber(ssrForm, tr("Distance"), QStringLiteral("renderSsrMaxDistance"), &RenderSettings::ssrMaxDistance, 0.01,
              100000.0, 0.5)
        ->setToolTip(tr("How far a reflected ray is marched through the depth buffer, in world units"));
    addNumber(ssrForm, tr("Roughness limit"), QStringLiteral("renderSsrMaxRoughness"), &RenderSettings::ssrMaxRoughness,
              0.01, 1.0, 0.05)
        ->setToolTip(tr("Surfaces rougher than this keep the sky's or VXGI's reflection"));
    addCheck(ssrForm, tr("Hierarchical march"), QStringLiteral("renderSsrHierarchical"), &RenderSettings::ssrHierarchical)
        ->setToolTip(tr("Rays pass over whole regions of a depth pyramid and see every pixel they cross (off: 32 "
                        "linear steps, which can step over thin or distant surfaces)"));
    column->addWidget(ssr);

    QGroupBox* fog = addSection(tr("Volumetric light (fog)"), QStringLiteral("renderVolumetric"), &RenderSettings::volumetric);
    auto* fogForm = static_cast<QFormLayout*>(fog->layout());
    addNumber(fogForm, tr("Density"), QStringLiteral("renderFogDensity"), &RenderSettings::fogDensity, 0.0001, 100.0, 0.01)
        ->setToolTip(tr("Extinction per world unit: light keeps e^(-density x distance) through the fog"));
    addNumber(fogForm, tr("Anisotropy"), QStringLiteral("renderFogAnisotropy"), &RenderSettings::fogAnisotropy, -0.95,
              0.95, 0.05)
        ->setToolTip(tr("0 scatters the sunlight evenly, towards 1 forward (bright around the sun)"));
    column->addWidget(fog);

    QGroupBox* transparency = addGroup(tr("Transparency"));
    auto* transparencyForm = static_cast<QFormLayout*>(transparency->layout());
    addCheck(transparencyForm, tr("Order-independent transparency"), QStringLiteral("renderOit"), &RenderSettings::oit)
        ->setToolTip(tr("Blended surfaces composited per pixel in depth order, right where they cross or enclose "
                        "each other (off: sorted back to front per object). The nearest 4 layers of a pixel are "
                        "exact, farther ones are averaged; costs 72 bytes a pixel while the scene has blended "
                        "surfaces"));
    column->addWidget(transparency);

    QGroupBox* sky = addGroup(tr("Sky"));
    auto* skyForm = static_cast<QFormLayout*>(sky->layout());
    addCheck(skyForm, tr("Atmospheric scattering behind the scene"), QStringLiteral("renderAtmosphere"),
             &RenderSettings::atmosphere)
        ->setToolTip(tr("A sky of air and haze lit by the sun: behind the scene, in the ambient light and as the path "
                        "tracer's environment"));
    column->addWidget(sky);

    QGroupBox* viewport = addGroup(tr("Viewport"));
    auto* viewportForm = static_cast<QFormLayout*>(viewport->layout());
    addCheck(viewportForm, tr("Frustum culling on the GPU"), QStringLiteral("renderFrustumCulling"),
             &RenderSettings::frustumCulling);
    addCheck(viewportForm, tr("Occlusion culling (Hi-Z)"), QStringLiteral("renderOcclusionCulling"),
             &RenderSettings::occlusionCulling)
        ->setToolTip(tr("With frustum culling: draws hidden behind nearer surfaces are skipped. Last frame's visible "
                        "draws go first, the rest are tested against their depth pyramid and drawn in the same "
                        "frame if anything of them shows"));
    addCheck(viewportForm, tr("Multi-draw indirect"), QStringLiteral("renderMultiDrawIndirect"),
             &RenderSettings::multiDrawIndirect)
        ->setToolTip(tr("With frustum culling: one GPU draw call per material instead of one per object"));
    addCheck(viewportForm, tr("Highlight the selection"), QStringLiteral("renderHighlightSelection"),
             &RenderSettings::highlightSelection);
    column->addWidget(viewport);
    column->addStretch(1);

    connect(document, &Document::renderSettingsChanged, this, &RenderSettingsPanel::refresh);
    connect(document, &Document::sceneReset, this, [this] {
        for (SessionSpinBox* box : m_sessions)
            box->endSession();
        refresh();
    });
    refresh();
}

void RenderSettingsPanel::addRenderScale(QFormLayout* form)
{
    // In percent: the steps a user picks (50, 75, ...) read better than 0.5, 0.75.
    auto* box = new SessionSpinBox(form->parentWidget());
    box->setObjectName(QStringLiteral("renderRenderScale"));
    box->setDecimals(0);
    box->setRange(100.0 * RenderSettings::kMinRenderScale, 100.0);
    box->setSingleStep(5.0);
    box->setSuffix(QStringLiteral(" %"));
    form->addRow(tr("Render scale"), box);
    guardWheel(box);
    // What happens to the missing pixels depends on TAA: said beside the control, not only in
    // a tooltip, so that nobody takes the stretched image for an upscaler.
    auto* how = new QLabel(form->parentWidget());
    how->setObjectName(QStringLiteral("renderScaleMode"));
    how->setWordWrap(true);
    form->addRow(how);
    connect(box, &SessionSpinBox::edited, this, [this](double percent, int interaction) {
        change([percent](RenderSettings& s) { s.renderScale = float(percent / 100.0); }, interaction);
    });
    m_refreshers.push_back([box, how](const RenderSettings& s) {
        box->setValueQuietly(100.0 * s.renderScale);
        const QString upscaled =
            tr("Reconstructed by Lucent's own temporal upscaler (in the spirit of AMD FSR2, which is not used)");
        const QString stretched = tr("Stretched bilinearly to the output (turn on TAA to upscale temporally)");
        box->setToolTip(tr("Rendered pixels per output pixel along each axis.") + QLatin1Char('\n') +
                        tr("Below 100 %: %1.").arg(s.taa ? upscaled : stretched));
        if (s.renderScale >= 1.0f)
            how->setText(tr("Every output pixel is rendered."));
        else
            how->setText(s.taa ? upscaled : stretched);
    });
    m_sessions.push_back(box);
}

QGroupBox* RenderSettingsPanel::addGroup(const QString& title)
{
    auto* group = new QGroupBox(title, this);
    new QFormLayout(group);
    return group;
}

QGroupBox* RenderSettingsPanel::addSection(const QString& title, const QString& name, bool RenderSettings::*on)
{
    QGroupBox* group = addGroup(title);
    group->setObjectName(name);
    // A checkable group box disables its children while unchecked: the effect's own controls.
    group->setCheckable(true);
    connect(group, &QGroupBox::toggled, this, [this, on](bool checked) {
        change([on, checked](RenderSettings& s) { s.*on = checked; });
    });
    m_refreshers.push_back([group, on](const RenderSettings& s) {
        const QSignalBlocker block(group);
        group->setChecked(s.*on);
    });
    return group;
}

QCheckBox* RenderSettingsPanel::addCheck(QFormLayout* form, const QString& text, const QString& name,
                                         bool RenderSettings::*field)
{
    auto* box = new QCheckBox(text, form->parentWidget());
    box->setObjectName(name);
    form->addRow(box);
    connect(box, &QCheckBox::toggled, this, [this, field](bool checked) {
        change([field, checked](RenderSettings& s) { s.*field = checked; });
    });
    m_refreshers.push_back([box, field](const RenderSettings& s) {
        const QSignalBlocker block(box);
        box->setChecked(s.*field);
    });
    return box;
}

SessionSpinBox* RenderSettingsPanel::addNumber(QFormLayout* form, const QString& label, const QString& name,
                                               float RenderSettings::*field, double minimum, double maximum,
                                               double step)
{
    auto* box = new SessionSpinBox(form->parentWidget());
    box->setObjectName(name);
    box->setDecimals(3);
    box->setRange(minimum, maximum);
    box->setSingleStep(step);
    form->addRow(label, box);
    guardWheel(box);
    connect(box, &SessionSpinBox::edited, this, [this, field](double value, int interaction) {
        change([field, value](RenderSettings& s) { s.*field = float(value); }, interaction);
    });
    m_refreshers.push_back([box, field](const RenderSettings& s) { box->setValueQuietly(s.*field); });
    m_sessions.push_back(box);
    return box;
}

QSpinBox* RenderSettingsPanel::addInteger(QFormLayout* form, const QString& label, const QString& name,
                                     int RenderSettings::*field, int minimum, int maximum)
{
    auto* box = new QSpinBox(form->parentWidget());
    box->setObjectName(name);
    box->setRange(minimum, maximum);
    box->setKeyboardTracking(false); // typing "16" is one edit, not 1 then 16
    form->addRow(label, box);
    guardWheel(box);
    connect(box, &QSpinBox::valueChanged, this, [this, field](int value) {
        change([field, value](RenderSettings& s) { s.*field = value; });
    });
    m_refreshers.push_back([box, field](const RenderSettings& s) {
        const QSignalBlocker block(box);
        box->setValue(s.*field);
    });
    return box;
}

void RenderSettingsPanel::guardWheel(QWidget* control)
{
    control->setFocusPolicy(Qt::StrongFocus); // a wheel turn alone gives no focus
    control->installEventFilter(this);
}

bool RenderSettingsPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Wheel && watched->isWidgetType() && !static_cast<QWidget*>(watched)->hasFocus()) {
        // To the scroll area's viewport the panel sits in, which scrolls.
        if (QWidget* outer = parentWidget())
            QCoreApplication::sendEvent(outer, event);
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

void RenderSettingsPanel::change(const std::function<void(RenderSettings&)>& edit, int interaction)
{
    RenderSettings settings = m_document->scene().editor.render;
    edit(settings);
    if (settings == m_document->scene().editor.render)
        return;
    m_document->undoStack()->push(new SetRenderSettingsCommand(m_document, settings, interaction));
}

void RenderSettingsPanel::refresh()
{
    const RenderSettings& s = m_document->scene().editor.render;
    for (const auto& show : m_refreshers)
        show(s);
}

} // namespace lucent
