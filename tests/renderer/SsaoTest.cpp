// SSAO (SsaoPass, RenderSettings::ssao) and the AgX tonemapper on headless EGL. A box stands on
// a floor under a bright sky and no other light: with SSAO the floor along the box's foot and
// the box's face just above the floor darken, the open floor beyond the radius does not, no
// pixel brightens and none turns NaN; a larger radius darkens a wider strip; direct light is
// untouched; its image is given back when SSAO is off. AgX on the GPU matches its CPU twin
// (pathtrace/DisplayTransform.h) and runs a bright saturated red towards white where ACES
// keeps it pure red.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "pathtrace/DisplayTransform.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <glm/glm.hpp>

#include <cmath>
#include <memory>

using namespace lucent;

class SsaoTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    static constexpr int kWidth = 192, kHeight = 128;
    const RenderCamera m_camera = shapes::lookAt({0.0f, 1.6f, 4.0f}, {0.0f, 0.3f, 1.0f}, {0, 1, 0}, 0.8f);

    /// A 2 m box on a 8 m floor, lit by a white sky (the ambient term SSAO scales) alone.
    static RenderScene boxOnFloor(bool directLightOnly = false)
    {
        RenderScene s;
        s.skyAmbient = directLightOnly ? glm::vec3(0.0f) : glm::vec3(1.0f);
        s.groundAmbient = directLightOnly ? glm::vec3(0.0f) : glm::vec3(0.5f);
        if (directLightOnly)
            s.lights.push_back(shapes::directionalLight(glm::normalize(glm::vec3(-0.3f, -1.0f, -0.5f)), glm::vec3(3.0f)));
        s.materials.push_back(shapes::lambert(glm::vec3(0.6f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 4.0f, 0);
        shapes::addBox(s, {-1.0f, 0.0f, -1.0f}, {1.0f, 1.0f, 1.0f}, 0, false);
        return s;
    }

    std::vector<float> render(bool ssao, float radius = 0.5f, float intensity = 1.0f)
    {
        m_renderer->settings().ssao = ssao;
        m_renderer->settings().ssaoRadius = radius;
        m_renderer->settings().ssaoIntensity = intensity;
        m_renderer->render(m_camera, kWidth, kHeight);
        return m_renderer->readLinear();
    }

    /// Mean luminance of the image over the pixels that world points of the rectangle
    /// a + s*u + t*v (s, t in [0, 1]) project to, sampled on a 16x16 grid.
    double meanOver(const std::vector<float>& img, glm::vec3 a, glm::vec3 u, glm::vec3 v) const
    {
        double sum = 0.0;
        int n = 0;
        const glm::mat4 vp = m_renderer->viewProj();
        for (int i = 0; i < 16; ++i)
            for (int j = 0; j < 16; ++j) {
                const glm::vec4 c = vp * glm::vec4(a + (i + 0.5f) / 16.0f * u + (j + 0.5f) / 16.0f * v, 1.0f);
                const int x = int((c.x / c.w * 0.5f + 0.5f) * kWidth), y = int((c.y / c.w * 0.5f + 0.5f) * kHeight);
                if (x < 0 || y < 0 || x >= kWidth || y >= kHeight)
                    continue;
                const float* p = &img[(std::size_t(y) * kWidth + x) * 4];
                sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
                ++n;
            }
        return n ? sum / n : -1.0;
    }

    static int nonFinite(const std::vector<float>& img)
    {
        int n = 0;
        for (float f : img)
            n += !std::isfinite(f);
        return n;
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->settings().highlightSelection = false;
        m_renderer->updateScene(boxOnFloor(), RenderChangeAll);
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void cornersDarkenAndOpenFloorDoesNot()
    {
        const std::vector<float> off = render(false), on = render(true);
        QCOMPARE(nonFinite(on), 0);
        // The floor in front of the box: a strip 10 cm deep along its foot, and a patch 0.8-1.2 m
        // out (beyond the 0.5 m radius, where nothing rises within it).
        const glm::vec3 across{1.0f, 0.0f, 0.0f}, deep{0.0f, 0.0f, 0.1f};
        const double footOff = meanOver(off, {-0.5f, 0.0f, 1.0f}, across, deep), footOn = meanOver(on, {-0.5f, 0.0f, 1.0f}, across, deep);
        const double farOff = meanOver(off, {-0.5f, 0.0f, 1.8f}, across, deep * 4.0f), farOn = meanOver(on, {-0.5f, 0.0f, 1.8f}, across, deep * 4.0f);
        // The box's front face, its lowest 10 cm and its top 30 cm.
        const glm::vec3 up{0.0f, 0.1f, 0.0f};
        const double faceLowOff = meanOver(off, {-0.5f, 0.0f, 1.0f}, across, up), faceLowOn = meanOver(on, {-0.5f, 0.0f, 1.0f}, across, up);
        const double faceTopOff = meanOver(off, {-0.5f, 0.6f, 1.0f}, across, up * 3.0f), faceTopOn = meanOver(on, {-0.5f, 0.6f, 1.0f}, across, up * 3.0f);
        qInfo("floor at the box's foot %.4f -> %.4f, floor 0.8-1.2 m out %.4f -> %.4f", footOff, footOn, farOff, farOn);
        qInfo("box face near the floor %.4f -> %.4f, face 0.6-0.9 m up %.4f -> %.4f", faceLowOff, faceLowOn, faceTopOff, faceTopOn);
        QVERIFY(footOff > 0.0 && farOff > 0.0 && faceLowOff > 0.0 && faceTopOff > 0.0);
        // Half the hemisphere of a point at the foot is the box: about half its sky is gone.
        QVERIFY2(footOn < 0.8 * footOff, "the floor along the box's foot darkens");
        QVERIFY2(faceLowOn < 0.8 * faceLowOff, "the box's face just above the floor darkens");
        QVERIFY2(std::abs(farOn - farOff) < 0.01 * farOff, "the open floor beyond the radius stays as it was");
        QVERIFY2(std::abs(faceTopOn - faceTopOff) < 0.01 * faceTopOff, "the face beyond the radius from the floor stays");
        int brighter = 0;
        for (std::size_t i = 0; i < on.size(); i += 4)
            brighter += on[i + 1] > off[i + 1] * 1.001f + 1e-6f;
        QCOMPARE(brighter, 0); // occlusion only takes light away
    }

    void radiusAndIntensityScaleTheDarkening()
    {
        const std::vector<float> off = render(false);
        // A strip 40-50 cm from the box's foot: inside a 1 m radius, outside a 0.25 m one.
        const glm::vec3 a{-0.5f, 0.0f, 1.4f}, across{1.0f, 0.0f, 0.0f}, deep{0.0f, 0.0f, 0.1f};
        const double base = meanOver(off, a, across, deep);
        const double small = meanOver(render(true, 0.25f), a, across, deep), large = meanOver(render(true, 1.0f), a, across, deep);
        const double none = meanOver(render(true, 1.0f, 0.0f), a, across, deep), strong = meanOver(render(true, 1.0f, 2.0f), a, across, deep);
        qInfo("strip 40-50 cm out: off %.4f, radius 0.25 %.4f, radius 1 %.4f, intensity 0 %.4f, intensity 2 %.4f", base, small,
              large, none, strong);
        QVERIFY2(std::abs(small - base) < 0.01 * base, "a 25 cm radius does not reach 40 cm out");
        QVERIFY2(large < 0.95 * base, "a 1 m radius does");
        QVERIFY2(std::abs(none - base) < 1e-3 * base, "intensity 0 changes nothing");
        QVERIFY2(strong < large - 0.02 * base, "intensity 2 darkens more than 1");
    }

    void directLightIsUntouched()
    {
        m_renderer->updateScene(boxOnFloor(true), RenderChangeAll);
        const std::vector<float> off = render(false), on = render(true);
        m_renderer->updateScene(boxOnFloor(), RenderChangeAll);
        double maxDiff = 0.0, peak = 0.0;
        for (std::size_t i = 0; i < on.size(); ++i) {
            maxDiff = std::max(maxDiff, double(std::abs(on[i] - off[i])));
            peak = std::max(peak, double(off[i]));
        }
        qInfo("direct light only: peak %.3f, largest change with SSAO %.2g", peak, maxDiff);
        QVERIFY(peak > 0.1);
        QCOMPARE(maxDiff, 0.0);
    }

    void imageIsGivenBackWhenOff()
    {
        auto targets = [&] { return m_renderer->memoryReport().rows[std::size_t(MemorySubsystem::RenderTargets)].gpuBytes; };
        render(false);
        const std::size_t without = targets();
        render(true);
        QCOMPARE(targets() - without, std::size_t(kWidth) * kHeight * 2); // one R16F image
        render(false);
        QCOMPARE(targets(), without);
    }

    void agxMatchesItsCpuTwinAndDesaturatesBrightColour()
    {
        // A wall of emitters seen flat on: grey steps and a bright saturated red.
        const glm::vec3 colours[4] = {{0.18f, 0.18f, 0.18f}, {1.0f, 1.0f, 1.0f}, {0.8f, 0.3f, 0.1f}, {40.0f, 0.0f, 0.0f}};
        RenderScene s;
        for (int i = 0; i < 4; ++i) {
            s.materials.push_back(shapes::emitter(colours[i]));
            shapes::addSquare(s, {-1.5f + float(i), 0.0f, 0.0f}, {0, 0, 1}, 0.5f, i);
        }
        m_renderer->updateScene(std::move(s), RenderChangeAll);
        m_renderer->settings().ssao = false;
        const RenderCamera camera = shapes::lookAt({0.0f, 0.0f, 3.0f}, {0, 0, 0}, {0, 1, 0}, 0.8f);
        auto display = [&](Tonemapper t) {
            m_renderer->settings().tonemapper = t;
            m_renderer->render(camera, kWidth, kHeight);
            return m_renderer->readDisplay();
        };
        const std::vector<std::uint8_t> agx = display(Tonemapper::Agx), aces = display(Tonemapper::Aces);
        m_renderer->settings().tonemapper = Tonemapper::Aces;
        m_renderer->updateScene(boxOnFloor(), RenderChangeAll);
        const glm::mat4 vp = m_renderer->viewProj();
        for (int i = 0; i < 4; ++i) {
            const glm::vec4 c = vp * glm::vec4(-1.5f + float(i), 0.0f, 0.0f, 1.0f);
            const int x = int((c.x / c.w * 0.5f + 0.5f) * kWidth), y = int((c.y / c.w * 0.5f + 0.5f) * kHeight);
            const std::uint8_t* g = &agx[(std::size_t(y) * kWidth + x) * 4];
            const std::uint8_t* a = &aces[(std::size_t(y) * kWidth + x) * 4];
            const glm::vec3 want = displayColor(colours[i], 1.0f, Tonemapper::Agx) * 255.0f;
            qInfo("radiance (%.2f %.2f %.2f): AgX (%d %d %d), CPU (%.1f %.1f %.1f), ACES (%d %d %d)", colours[i].x, colours[i].y,
                  colours[i].z, g[0], g[1], g[2], want.x, want.y, want.z, a[0], a[1], a[2]);
            // The HDR target is half float: 2 levels of 255 cover its rounding and the shader's.
            for (int k = 0; k < 3; ++k)
                QVERIFY2(std::abs(double(g[k]) - want[k]) <= 2.0, "GPU and CPU AgX agree");
        }
        // The bright red: ACES clips it to pure red, AgX runs it towards white.
        const glm::vec4 c = vp * glm::vec4(1.5f, 0.0f, 0.0f, 1.0f);
        const std::size_t at = (std::size_t(int((c.y / c.w * 0.5f + 0.5f) * kHeight)) * kWidth +
                                int((c.x / c.w * 0.5f + 0.5f) * kWidth)) * 4;
        QVERIFY(aces[at] == 255 && aces[at + 1] == 0);
        QVERIFY2(agx[at] > 200 && agx[at + 1] > 100, "AgX desaturates bright red");
    }
};

QTEST_GUILESS_MAIN(SsaoTest)
#include "SsaoTest.moc"
