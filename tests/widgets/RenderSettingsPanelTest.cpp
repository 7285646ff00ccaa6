// The inspector's Render tab and the View menu's render switches in the whole editor window (GL on
// Xvfb): a control edits the document's render settings through the undo stack, the renderer
// draws with them, the menu and the panel show the same values after edits, undo and loads, and
// the settings come back with the saved file.
#include "InspectorDock.h"
#include "MainWindow.h"
#include "RenderSettingsPanel.h"
#include "Renderer.h"
#include "SessionSpinBox.h"
#include "Viewport.h"
#include "commands/SetRenderSettingsCommand.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <QWheelEvent>

#include <bit>
#include <functional>
#include <memory>

using namespace lucent;

class RenderSettingsPanelTest : public QObject
{
    Q_OBJECT
private:
    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    Document* doc() const { return m_window->document(); }
    const RenderSettings& settings() const { return doc()->scene().editor.render; }
    const RenderSettings& drawn() const { return m_window->viewport()->renderer()->settings(); }
    RenderSettingsPanel* panel() const { return m_window->inspectorDock()->renderSettingsPanel(); }
    template <class T> T* control(const char* name) const
    {
        T* c = panel()->findChild<T*>(QString::fromLatin1(name));
        if (!c)
            qWarning("no control %s", name);
        return c;
    }
    QAction* action(const char* name) const { return m_window->findChild<QAction*>(QString::fromLatin1(name)); }
    /// Sum of squared differences of horizontally and vertically adjacent pixels (grey).
    static double edgeEnergy(const QImage& image)
    {
        double sum = 0.0;
        for (int y = 0; y + 1 < image.height(); ++y)
            for (int x = 0; x + 1 < image.width(); ++x) {
                const int g = qGray(image.pixel(x, y));
                const int dx = qGray(image.pixel(x + 1, y)) - g, dy = qGray(image.pixel(x, y + 1)) - g;
                sum += double(dx * dx + dy * dy);
            }
        return sum;
    }
    /// A spin-box session as the user has it: a value typed, then Enter.
    static void edit(SessionSpinBox* box, double value)
    {
        box->setValue(value);
        emit box->editingFinished();
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_widgets_render_settings"));
        QSettings().clear();
        QVERIFY(m_dir.isValid());
        m_window = std::make_unique<MainWindow>();
        m_window->setInteractive(false);
        m_window->resize(1000, 700);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_window->viewport()->grabFramebuffer();
        QVERIFY2(m_window->viewport()->renderer(), qPrintable(m_window->viewport()->rendererError()));
    }
    void init() { m_window->newDocument(); }

    void renderTabHoldsThePanel()
    {
        QTabWidget* tabs = m_window->inspectorDock()->tabs();
        QCOMPARE(tabs->count(), 2);
        QCOMPARE(tabs->tabText(1), QStringLiteral("Render"));
        m_window->inspectorDock()->showRenderSettings();
        QVERIFY(panel()->isVisible());
        QCOMPARE(control<QGroupBox>("renderBloom")->isChecked(), settings().bloom);
        QCOMPARE(control<SessionSpinBox>("renderExposure")->value(), double(settings().exposure));
        QCOMPARE(control<QComboBox>("renderShadowMapSize")->currentData().toInt(), settings().shadowMapSize);
        QCOMPARE(control<QSpinBox>("renderConeTemporalFrames")->value(), settings().coneTemporalFrames);
        tabs->setCurrentIndex(0);
    }

    void everyControlEditsTheDocumentWithUndo()
    {
        QUndoStack* undo = doc()->undoStack();
        const RenderSettings defaults = settings();
        struct Step
        {
            const char* what;
            std::function<void()> change;
            std::function<bool(const RenderSettings&)> changed;
        };
        const std::vector<Step> steps = {
            {"exposure", [this] { edit(control<SessionSpinBox>("renderExposure"), 2.5); },
             [](const RenderSettings& s) { return s.exposure == 2.5f; }},
            {"tonemapper", [this] { control<QComboBox>("renderTonemapper")->setCurrentIndex(1); },
             [](const RenderSettings& s) { return s.tonemapper == Tonemapper::Agx; }},
            {"taa", [this] { control<QCheckBox>("renderTaa")->setChecked(true); },
             [](const RenderSettings& s) { return s.taa; }},
            {"render scale", [this] { edit(control<SessionSpinBox>("renderRenderScale"), 50.0); },
             [](const RenderSettings& s) { return s.renderScale == 0.5f; }},
            {"shadows", [this] { control<QGroupBox>("renderShadows")->setChecked(false); },
             [](const RenderSettings& s) { return !s.shadows; }},
            {"ray-traced shadows", [this] { control<QCheckBox>("renderRayTracedShadows")->setChecked(true); },
             [](const RenderSettings& s) { return s.rayTracedShadows; }},
            {"shadow map", [this] { control<QComboBox>("renderShadowMapSize")->setCurrentIndex(0); },
             [](const RenderSettings& s) { return s.shadowMapSize == 256; }},
            {"vxgi", [this] { control<QGroupBox>("renderVxgi")->setChecked(true); },
             [](const RenderSettings& s) { return s.vxgi; }},
            {"cone scale", [this] { control<QSpinBox>("renderConeTraceScale")->setValue(3); },
             [](const RenderSettings& s) { return s.coneTraceScale == 3; }},
            {"cone frames", [this] { control<QSpinBox>("renderConeTemporalFrames")->setValue(4); },
             [](const RenderSettings& s) { return s.coneTemporalFrames == 4; }},
            {"bloom", [this] { control<QGroupBox>("renderBloom")->setChecked(true); },
             [](const RenderSettings& s) { return s.bloom; }},
            {"bloom threshold", [this] { edit(control<SessionSpinBox>("renderBloomThreshold"), 2.0); },
             [](const RenderSettings& s) { return s.bloomThreshold == 2.0f; }},
            {"bloom strength", [this] { edit(control<SessionSpinBox>("renderBloomStrength"), 0.75); },
             [](const RenderSettings& s) { return s.bloomStrength == 0.75f; }},
            {"ssao", [this] { control<QGroupBox>("renderSsao")->setChecked(true); },
             [](const RenderSettings& s) { return s.ssao; }},
            {"ssao radius", [this] { edit(control<SessionSpinBox>("renderSsaoRadius"), 1.5); },
             [](const RenderSettings& s) { return s.ssaoRadius == 1.5f; }},
            {"ssao intensity", [this] { edit(control<SessionSpinBox>("renderSsaoIntensity"), 2.0); },
             [](const RenderSettings& s) { return s.ssaoIntensity == 2.0f; }},
            {"ssr", [this] { control<QGroupBox>("renderSsr")->setChecked(true); },
             [](const RenderSettings& s) { return s.ssr; }},
            {"ssr distance", [this] { edit(control<SessionSpinBox>("renderSsrMaxDistance"), 4.0); },
             [](const RenderSettings& s) { return s.ssrMaxDistance == 4.0f; }},
            {"ssr roughness", [this] { edit(control<SessionSpinBox>("renderSsrMaxRoughness"), 0.3); },
             [](const RenderSettings& s) { return std::abs(s.ssrMaxRoughness - 0.3f) < 1e-6f; }},
            {"ssr march", [this] { control<QCheckBox>("renderSsrHierarchical")->setChecked(false); },
             [](const RenderSettings& s) { return !s.ssrHierarchical; }},
            {"fog", [this] { control<QGroupBox>("renderVolumetric")->setChecked(true); },
             [](const RenderSettings& s) { return s.volumetric; }},
            {"fog density", [this] { edit(control<SessionSpinBox>("renderFogDensity"), 0.2); },
             [](const RenderSettings& s) { return std::abs(s.fogDensity - 0.2f) < 1e-6f; }},
            {"fog anisotropy", [this] { edit(control<SessionSpinBox>("renderFogAnisotropy"), 0.3); },
             [](const RenderSettings& s) { return std::abs(s.fogAnisotropy - 0.3f) < 1e-6f; }},
            {"atmosphere", [this] { control<QCheckBox>("renderAtmosphere")->setChecked(true); },
             [](const RenderSettings& s) { return s.atmosphere; }},
            {"oit", [this] { control<QCheckBox>("renderOit")->setChecked(true); },
             [](const RenderSettings& s) { return s.oit; }},
            {"occlusion culling", [this] { control<QCheckBox>("renderOcclusionCulling")->setChecked(true); },
             [](const RenderSettings& s) { return s.occlusionCulling; }},
            {"multi-draw", [this] { control<QCheckBox>("renderMultiDrawIndirect")->setChecked(false); },
             [](const RenderSettings& s) { return !s.multiDrawIndirect; }},
            {"culling", [this] { control<QCheckBox>("renderFrustumCulling")->setChecked(false); },
             [](const RenderSettings& s) { return !s.frustumCulling; }},
            {"highlight", [this] { control<QCheckBox>("renderHighlightSelection")->setChecked(false); },
             [](const RenderSettings& s) { return !s.highlightSelection; }},
        };
        // Sections are switched on first where their controls are disabled while off.
        QVERIFY(!control<SessionSpinBox>("renderBloomThreshold")->isEnabled());
        QVERIFY(!control<SessionSpinBox>("renderSsaoRadius")->isEnabled());
        QVERIFY(!control<SessionSpinBox>("renderSsrMaxDistance")->isEnabled());
        QVERIFY(!control<QSpinBox>("renderConeTraceScale")->isEnabled());
        for (const Step& step : steps) {
            if (QByteArray(step.what) == "ray-traced shadows" || QByteArray(step.what) == "shadow map")
                control<QGroupBox>("renderShadows")->setChecked(true); // re-enable the section
            const int before = undo->count();
            const RenderSettings previous = settings();
            step.change();
            QVERIFY2(step.changed(settings()), step.what);
            QVERIFY2(undo->count() > before, step.what);
            // The control edits its own field and no other.
            QVERIFY2(std::popcount(SetRenderSettingsCommand::changedFields(previous, settings())) == 1, step.what);
            QVERIFY2(drawn() == settings(), step.what); // the renderer draws with them at once
        }
        QVERIFY(doc()->isModified());
        QVERIFY(control<SessionSpinBox>("renderBloomThreshold")->isEnabled());
        // Undo walks back through every state, the panel showing each.
        while (undo->canUndo()) {
            undo->undo();
            QVERIFY(drawn() == settings());
        }
        QVERIFY(settings() == defaults);
        QCOMPARE(control<SessionSpinBox>("renderExposure")->value(), double(defaults.exposure));
        QCOMPARE(control<QComboBox>("renderTonemapper")->currentIndex(), 0);
        QCOMPARE(control<QGroupBox>("renderShadows")->isChecked(), true);
        QCOMPARE(control<QGroupBox>("renderBloom")->isChecked(), false);
        QCOMPARE(control<QCheckBox>("renderFrustumCulling")->isChecked(), true);
        QCOMPARE(control<QCheckBox>("renderOit")->isChecked(), false);
        QVERIFY(control<QCheckBox>("renderOit")->toolTip().contains(QStringLiteral("depth order")));
        QCOMPARE(control<SessionSpinBox>("renderRenderScale")->value(), 100.0);
        QVERIFY(!doc()->isModified());
    }

    void renderScaleSaysWhatFillsThePixels()
    {
        auto* scale = control<SessionSpinBox>("renderRenderScale");
        auto* how = control<QLabel>("renderScaleMode");
        QCOMPARE(scale->minimum(), 100.0 * RenderSettings::kMinRenderScale);
        QCOMPARE(scale->maximum(), 100.0);
        QCOMPARE(how->text(), QStringLiteral("Every output pixel is rendered."));
        const QImage full = m_window->viewport()->grabFramebuffer();

        // Without TAA the smaller image is stretched, and says so: no upscaler is claimed.
        edit(scale, 50.0);
        QCOMPARE(settings().renderScale, 0.5f);
        QCOMPARE(drawn().renderScale, 0.5f);
        QCOMPARE(doc()->undoStack()->undoText(), QStringLiteral("Change render scale"));
        QVERIFY2(how->text().startsWith(QStringLiteral("Stretched bilinearly")), qPrintable(how->text()));
        QVERIFY(!how->text().contains(QStringLiteral("upscaler")));
        QVERIFY(scale->toolTip().contains(QStringLiteral("Stretched bilinearly")));
        const QImage half = m_window->viewport()->grabFramebuffer();
        QCOMPARE(half.size(), full.size()); // the output keeps its size
        QVERIFY(half != full);
        // Stretched: each rendered step spreads over two pixels, so the image has less edge energy.
        const double fullEdges = edgeEnergy(full), halfEdges = edgeEnergy(half);
        QVERIFY2(halfEdges < 0.9 * fullEdges, qPrintable(QStringLiteral("%1 vs %2").arg(halfEdges).arg(fullEdges)));

        // With TAA, Lucent's own upscaler, named as such.
        control<QCheckBox>("renderTaa")->setChecked(true);
        const QString upscaler =
            QStringLiteral("Lucent's own temporal upscaler (in the spirit of AMD FSR2, which is not used)");
        QVERIFY2(how->text().contains(upscaler), qPrintable(how->text()));
        QVERIFY(scale->toolTip().contains(upscaler));
        control<QCheckBox>("renderTaa")->setChecked(false);
        QVERIFY(how->text().startsWith(QStringLiteral("Stretched bilinearly")));

        doc()->undoStack()->undo(); // TAA off
        doc()->undoStack()->undo(); // TAA on
        doc()->undoStack()->undo(); // the scale
        QCOMPARE(settings().renderScale, 1.0f);
        QCOMPARE(scale->value(), 100.0);
        QCOMPARE(how->text(), QStringLiteral("Every output pixel is rendered."));
        QCOMPARE(m_window->viewport()->grabFramebuffer(), full);
    }

    void sessionIsOneUndoStep()
    {
        QUndoStack* undo = doc()->undoStack();
        const int before = undo->count();
        SessionSpinBox* exposure = control<SessionSpinBox>("renderExposure");
        for (int i = 1; i <= 5; ++i)
            exposure->stepUp(); // holding the arrow
        emit exposure->editingFinished();
        QCOMPARE(undo->count(), before + 1);
        QCOMPARE(settings().exposure, 1.5f);
        exposure->stepUp();
        emit exposure->editingFinished();
        QCOMPARE(undo->count(), before + 2);
        undo->undo();
        undo->undo();
        QCOMPARE(settings().exposure, 1.0f);
    }

    void shadowMapSizeOnlyWhereAMapIsDrawn()
    {
        auto* mapSize = control<QComboBox>("renderShadowMapSize");
        QVERIFY(mapSize->isEnabled());
        control<QCheckBox>("renderRayTracedShadows")->setChecked(true);
        QVERIFY(!mapSize->isEnabled()); // rays instead of maps
        control<QGroupBox>("renderVxgi")->setChecked(true);
        QVERIFY(mapSize->isEnabled()); // VXGI's light injection still reads the map
        control<QGroupBox>("renderShadows")->setChecked(false);
        QVERIFY(!mapSize->isEnabled());
        QVERIFY(!control<QCheckBox>("renderRayTracedShadows")->isEnabled());
        doc()->undoStack()->undo();
        QVERIFY(mapSize->isEnabled());
        QVERIFY(control<QCheckBox>("renderRayTracedShadows")->isEnabled());
    }

    void wheelOverAnUnfocusedControlChangesNothing()
    {
        // Scrolling down the tab passes over spin boxes and combos: they must not change.
        m_window->inspectorDock()->showRenderSettings();
        control<QGroupBox>("renderBloom")->setChecked(true);
        const int steps = doc()->undoStack()->count();
        for (QWidget* c : std::initializer_list<QWidget*>{control<SessionSpinBox>("renderBloomThreshold"),
                                                        control<QComboBox>("renderTonemapper"),
                                                        control<QSpinBox>("renderConeTemporalFrames")}) {
            QVERIFY(!c->hasFocus());
            QWheelEvent wheel(QPointF(5, 5), c->mapToGlobal(QPointF(5, 5)), QPoint(), QPoint(0, -120), Qt::NoButton,
                              Qt::NoModifier, Qt::NoScrollPhase, false);
            QCoreApplication::sendEvent(c, &wheel);
        }
        QCOMPARE(doc()->undoStack()->count(), steps);
        QCOMPARE(settings().bloomThreshold, RenderSettings{}.bloomThreshold);
        QCOMPARE(settings().tonemapper, Tonemapper::Aces);
        doc()->undoStack()->undo();
        m_window->inspectorDock()->tabs()->setCurrentIndex(0);
    }

    void viewMenuAndPanelStayInStep()
    {
        for (const char* name : {"globalIllumination", "rayTracedShadows", "bloom"})
            QVERIFY2(action(name), name);
        QCOMPARE(action("bloom")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
        QCOMPARE(action("globalIllumination")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G));
        QCOMPARE(action("rayTracedShadows")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T));
        auto* bloom = control<QGroupBox>("renderBloom");
        QUndoStack* undo = doc()->undoStack();
        // The menu: an undoable edit, shown in the panel.
        action("bloom")->trigger();
        QVERIFY(settings().bloom);
        QVERIFY(drawn().bloom);
        QVERIFY(bloom->isChecked());
        QCOMPARE(undo->count(), 1);
        QCOMPARE(undo->text(0), QStringLiteral("Switch bloom"));
        // The panel: shown in the menu.
        bloom->setChecked(false);
        QVERIFY(!settings().bloom);
        QVERIFY(!action("bloom")->isChecked());
        undo->undo();
        QVERIFY(action("bloom")->isChecked());
        QVERIFY(bloom->isChecked());
        QVERIFY(drawn().bloom);
        undo->undo();
        QVERIFY(!action("bloom")->isChecked());
        QVERIFY(!bloom->isChecked());
        QVERIFY(!drawn().bloom);
        // The other two switches go the same way.
        action("globalIllumination")->trigger();
        QVERIFY(settings().vxgi && control<QGroupBox>("renderVxgi")->isChecked());
        control<QCheckBox>("renderRayTracedShadows")->setChecked(true);
        QVERIFY(action("rayTracedShadows")->isChecked());
        undo->undo();
        undo->undo();
        QVERIFY(!action("globalIllumination")->isChecked() && !action("rayTracedShadows")->isChecked());
    }

    void exposureChangesTheImage()
    {
        const QImage before = m_window->viewport()->grabFramebuffer();
        edit(control<SessionSpinBox>("renderExposure"), 4.0);
        const QImage brighter = m_window->viewport()->grabFramebuffer();
        QVERIFY(brighter != before);
        double sumBefore = 0.0, sumAfter = 0.0;
        for (int y = 0; y < before.height(); y += 4)
            for (int x = 0; x < before.width(); x += 4) {
                sumBefore += qGray(before.pixel(x, y));
                sumAfter += qGray(brighter.pixel(x, y));
            }
        QVERIFY2(sumAfter > 1.1 * sumBefore, qPrintable(QStringLiteral("%1 vs %2").arg(sumAfter).arg(sumBefore)));
        doc()->undoStack()->undo();
        QCOMPARE(m_window->viewport()->grabFramebuffer(), before);
    }

    void settingsComeBackWithTheFile()
    {
        edit(control<SessionSpinBox>("renderExposure"), 1.75);
        edit(control<SessionSpinBox>("renderRenderScale"), 75.0);
        control<QComboBox>("renderTonemapper")->setCurrentIndex(1);
        control<QGroupBox>("renderSsao")->setChecked(true);
        edit(control<SessionSpinBox>("renderSsaoRadius"), 0.8);
        action("bloom")->trigger();
        control<QCheckBox>("renderOit")->setChecked(true);
        control<QCheckBox>("renderOcclusionCulling")->setChecked(true);
        const RenderSettings saved = settings();
        const QString path = m_dir.filePath(QStringLiteral("settings.gltf"));
        QVERIFY2(m_window->saveFile(path), qPrintable(m_window->lastError()));
        QVERIFY(!doc()->isModified());

        m_window->newDocument(); // a new document: the defaults, everywhere
        QVERIFY(settings() == RenderSettings{});
        QVERIFY(drawn() == RenderSettings{});
        QVERIFY(!action("bloom")->isChecked());
        QCOMPARE(control<QComboBox>("renderTonemapper")->currentIndex(), 0);

        QVERIFY(m_window->openFile(path));
        QVERIFY(settings() == saved);
        QVERIFY(drawn() == saved);
        QVERIFY(action("bloom")->isChecked());
        QVERIFY(control<QGroupBox>("renderSsao")->isChecked());
        QVERIFY(control<QCheckBox>("renderOit")->isChecked());
        QVERIFY(control<QCheckBox>("renderOcclusionCulling")->isChecked());
        QCOMPARE(control<QComboBox>("renderTonemapper")->currentIndex(), 1);
        QCOMPARE(control<SessionSpinBox>("renderExposure")->value(), 1.75);
        QCOMPARE(control<SessionSpinBox>("renderSsaoRadius")->value(), 0.8);
        QCOMPARE(control<SessionSpinBox>("renderRenderScale")->value(), 75.0);
        QVERIFY(!doc()->isModified());
        QVERIFY(!doc()->undoStack()->canUndo());
    }

    void cleanupTestCase() { m_window.reset(); }
};

QTEST_MAIN(RenderSettingsPanelTest)
#include "RenderSettingsPanelTest.moc"
