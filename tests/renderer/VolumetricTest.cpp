// Volumetric light (VolumetricPass, RenderSettings::volumetric) on headless EGL. A fog with no
// light in it only attenuates: a glowing wall 5 m away keeps e^(-density * 5) of its light, as
// Beer-Lambert says. Under a sun from straight above and a roof over the left half of the
// scene, the fog on the right (in the sun) brightens far more than the fog in the roof's
// shadow: the light has shafts. A point light glows in the fog around it, in proportion to its
// intensity, and not at all from inside a closed box (its shadow cube). No pixel turns NaN.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <cmath>
#include <memory>

using namespace lucent;

class VolumetricTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    static constexpr int kSize = 64;
    const RenderCamera m_camera = shapes::lookAt({0.0f, 1.0f, 0.0f}, {0.0f, 1.0f, -5.0f}, {0, 1, 0}, 0.9f);

    std::vector<float> render(bool fog, float density)
    {
        m_renderer->settings().volumetric = fog;
        m_renderer->settings().fogDensity = density;
        m_renderer->render(m_camera, kSize, kSize);
        return m_renderer->readLinear();
    }

    /// Mean green over columns [x0, x1) and the middle half of the rows.
    static double columns(const std::vector<float>& img, int x0, int x1)
    {
        double sum = 0.0;
        int n = 0;
        for (int y = kSize / 4; y < 3 * kSize / 4; ++y)
            for (int x = x0; x < x1; ++x, ++n)
                sum += img[(std::size_t(y) * kSize + x) * 4 + 1];
        return sum / n;
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->settings().highlightSelection = false;
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void unlitFogAttenuatesAsBeerLambertSays()
    {
        RenderScene s;
        s.skyAmbient = s.groundAmbient = glm::vec3(0.0f); // no light to scatter
        s.materials.push_back(shapes::emitter(glm::vec3(1.0f)));
        shapes::addSquare(s, {0.0f, 1.0f, -5.0f}, {0, 0, 1}, 20.0f, 0);
        m_renderer->updateScene(std::move(s), RenderChangeAll);
        const float density = 0.1f;
        const std::vector<float> off = render(false, density), on = render(true, density);
        // The centre pixel looks straight at the wall, 5 m away.
        const std::size_t c = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4 + 1;
        const double expected = std::exp(-density * 5.0), measured = on[c] / off[c];
        qInfo("transmittance to the wall 5 m away: %.4f, Beer-Lambert %.4f", measured, expected);
        QVERIFY(off[c] > 0.9f);
        QVERIFY2(std::abs(measured - expected) < 0.02 * expected, "e^(-density * distance)");
        int brighter = 0, nonFinite = 0;
        for (std::size_t i = 0; i < on.size(); ++i) {
            brighter += on[i] > off[i] + 1e-6f;
            nonFinite += !std::isfinite(on[i]);
        }
        QCOMPARE(brighter, 0);
        QCOMPARE(nonFinite, 0);
    }

    void sunlitFogHasShafts()
    {
        RenderScene s;
        s.skyAmbient = s.groundAmbient = glm::vec3(0.01f);
        s.materials.push_back(shapes::lambert(glm::vec3(0.2f)));
        shapes::addSquare(s, {0.0f, 0.0f, -3.0f}, {0, 1, 0}, 8.0f, 0);   // ground
        shapes::addSquare(s, {0.0f, 4.0f, -5.0f}, {0, 0, 1}, 8.0f, 0);   // back wall
        shapes::addQuad(s, {-12.0f, 3.0f, 2.0f}, {0.0f, 3.0f, 2.0f}, {0.0f, 3.0f, -8.0f}, {-12.0f, 3.0f, -8.0f}, 0); // roof, left
        shapes::addQuad(s, {-12.0f, 3.0f, -8.0f}, {0.0f, 3.0f, -8.0f}, {0.0f, 3.0f, 2.0f}, {-12.0f, 3.0f, 2.0f}, 0); // both faces
        s.lights.push_back(shapes::directionalLight({0.0f, -1.0f, 0.0f}, glm::vec3(5.0f)));
        m_renderer->updateScene(std::move(s), RenderChangeAll);
        const std::vector<float> off = render(false, 0.2f), on = render(true, 0.2f);
        // Left quarter of the image: rays through the roof's shadow; right quarter: the sun.
        const double shadowGain = columns(on, 0, kSize / 4) - columns(off, 0, kSize / 4);
        const double sunGain = columns(on, 3 * kSize / 4, kSize) - columns(off, 3 * kSize / 4, kSize);
        qInfo("fog gain in the roof's shadow %.4f, in the sun %.4f", shadowGain, sunGain);
        QVERIFY2(sunGain > 0.05, "the sunlit fog glows");
        QVERIFY2(sunGain > 4.0 * std::max(shadowGain, 0.0), "the shadowed fog far less: the light has shafts");
        int nonFinite = 0;
        for (float f : on)
            nonFinite += !std::isfinite(f);
        QCOMPARE(nonFinite, 0);
    }

    void pointLightGlowsInTheFog()
    {
        // A dark room of black walls and a point light to the right of the view, 3 m ahead: the
        // fog glows around it; twice the intensity, twice the glow; boxed in, no glow at all.
        auto room = [](float intensity, bool boxed) {
            RenderScene s;
            s.skyAmbient = s.groundAmbient = glm::vec3(0.0f);
            s.materials.push_back(shapes::lambert(glm::vec3(0.0f)));
            shapes::addBox(s, {-6.0f, -2.0f, -8.0f}, {6.0f, 5.0f, 3.0f}, 0, true);
            const glm::vec3 at(1.5f, 1.0f, -3.0f);
            if (boxed)
                shapes::addBox(s, at - 0.3f, at + 0.3f, 0, true); // faces inwards: the light's cube sees them
            s.lights.push_back(shapes::pointLight(at, glm::vec3(intensity)));
            return s;
        };
        m_renderer->updateScene(room(2.0f, false), RenderChangeAll);
        const std::vector<float> off = render(false, 0.1f), on = render(true, 0.1f);
        m_renderer->updateScene(room(4.0f, false), RenderChangeAll);
        const std::vector<float> brighter = render(true, 0.1f);
        m_renderer->updateScene(room(2.0f, true), RenderChangeAll);
        const std::vector<float> boxed = render(true, 0.1f);
        const double nearLight = columns(on, 3 * kSize / 4, kSize) - columns(off, 3 * kSize / 4, kSize);
        const double farFromIt = columns(on, 0, kSize / 4) - columns(off, 0, kSize / 4);
        const double doubled = columns(brighter, 3 * kSize / 4, kSize) - columns(off, 3 * kSize / 4, kSize);
        // Outside the small box (the middle columns of the view, away from where it stands).
        const double boxedGain = columns(boxed, 0, kSize / 2) - columns(off, 0, kSize / 2);
        qInfo("point light in fog: gain %.4f beside it, %.4f across the view; doubled intensity %.4f; boxed in %.6f",
              nearLight, farFromIt, doubled, boxedGain);
        QVERIFY2(nearLight > 0.01, "the fog around the light glows");
        QVERIFY2(nearLight > 2.0 * farFromIt, "more near the light than across the view");
        QVERIFY2(std::abs(doubled - 2.0 * nearLight) < 0.02 * doubled, "in proportion to the intensity");
        QVERIFY2(boxedGain < 0.02 * columns(on, 0, kSize / 2), "its shadow cube keeps a boxed light out of the fog");
        int nonFinite = 0;
        for (float f : on)
            nonFinite += !std::isfinite(f);
        QCOMPARE(nonFinite, 0);
    }
};

QTEST_GUILESS_MAIN(VolumetricTest)
#include "VolumetricTest.moc"
