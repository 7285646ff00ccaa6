// The atmospheric scattering sky (AtmospherePass, RenderSettings::atmosphere) on headless EGL:
// the sky's pixels change and the surfaces only by the ambient term, which takes the sky's
// cosine-weighted mean; the zenith is blue; the horizon towards a low sun is redder than towards
// a high one and brighter than the horizon away from it (haze scatters forward); no NaN; the
// table is given back when the sky is turned off. The CPU's sky (AtmosphereSky) is the raster's,
// and as the path tracer's environment it lights a floor as the raster's ambient term does.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "passes/AtmospherePass.h"
#include "PathTracerTestScenes.h"
#include "scene/AtmosphereSky.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <cmath>
#include <memory>

using namespace lucent;

class AtmosphereTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    static constexpr int kSize = 64;

    /// A grey block below the view's centre and a sun `elevation` degrees up towards +z.
    static RenderScene scene(float elevation)
    {
        RenderScene s;
        s.materials.push_back(shapes::lambert(glm::vec3(0.5f)));
        shapes::addBox(s, {-0.3f, -0.6f, 1.5f}, {0.3f, -0.2f, 2.0f}, 0, false);
        const float e = glm::radians(elevation);
        s.lights.push_back(shapes::directionalLight(-glm::vec3(0.0f, std::sin(e), std::cos(e)), glm::vec3(4.0f)));
        return s;
    }

    std::vector<float> render(bool atmosphere, const RenderCamera& camera)
    {
        m_renderer->settings().atmosphere = atmosphere;
        m_renderer->render(camera, kSize, kSize);
        return m_renderer->readLinear();
    }

    static glm::vec3 centre(const std::vector<float>& img)
    {
        glm::vec3 sum(0.0f);
        for (int y = kSize / 2 - 2; y < kSize / 2 + 2; ++y)
            for (int x = kSize / 2 - 2; x < kSize / 2 + 2; ++x)
                sum += glm::vec3(img[(std::size_t(y) * kSize + x) * 4], img[(std::size_t(y) * kSize + x) * 4 + 1],
                                 img[(std::size_t(y) * kSize + x) * 4 + 2]);
        return sum / 16.0f;
    }

    /// The horizon just above the centre of a view along `dir` (y = 0).
    glm::vec3 horizon(float sunElevation, glm::vec3 dir)
    {
        m_renderer->updateScene(scene(sunElevation), RenderChangeAll);
        const std::vector<float> img = render(true, shapes::lookAt({0, 0, 0}, glm::vec3(dir.x, 0.05f, dir.z), {0, 1, 0}, 0.3f));
        return centre(img);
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

    void theSkyChangesAndTheSurfacesTakeItsAmbient()
    {
        const RenderScene sunAt30 = scene(30.0f);
        const RenderCamera camera = shapes::lookAt({0, 0, 0}, {0.0f, -0.1f, 1.0f}, {0, 1, 0}, 1.0f);
        m_renderer->updateScene(sunAt30, RenderChangeAll);
        const std::vector<float> on = render(true, camera);
        // The flat sky set to the atmosphere's ambient colour: surfaces as with the atmosphere.
        RenderScene flatSky = sunAt30;
        flatSky.skyAmbient = AtmosphereSky::ambientSky(sunAt30);
        m_renderer->updateScene(flatSky, RenderChangeAll);
        const std::vector<float> off = render(false, camera);
        int geometry = 0, geometryChanged = 0, skyChanged = 0, nonFinite = 0;
        for (std::size_t i = 0; i < on.size(); i += 4) {
            // Without the atmosphere the sky is the flat clear colour (stored in half floats).
            const glm::vec3 flat = flatSky.skyAmbient;
            const bool sky = std::abs(off[i] - flat.r) < 1e-3f && std::abs(off[i + 1] - flat.g) < 1e-3f &&
                             std::abs(off[i + 2] - flat.b) < 1e-3f;
            const bool changed = on[i] != off[i] || on[i + 1] != off[i + 1] || on[i + 2] != off[i + 2];
            for (int k = 0; k < 3; ++k)
                nonFinite += !std::isfinite(on[i + k]);
            if (sky)
                skyChanged += changed;
            else {
                ++geometry;
                geometryChanged += changed;
            }
        }
        qInfo("ambient sky of the atmosphere, sun 30 degrees up: %.4f %.4f %.4f (the flat default %.4f %.4f %.4f)",
              flatSky.skyAmbient.r, flatSky.skyAmbient.g, flatSky.skyAmbient.b, sunAt30.skyAmbient.r, sunAt30.skyAmbient.g,
              sunAt30.skyAmbient.b);
        qInfo("%d of %d sky pixels changed; %d of %d surface pixels differ from the flat sky of the same ambient", skyChanged,
              kSize * kSize - geometry, geometryChanged, geometry);
        QVERIFY(geometry > 50);
        QCOMPARE(geometryChanged, 0);
        QVERIFY(skyChanged > kSize * kSize / 2);
        QCOMPARE(nonFinite, 0);
        QVERIFY(flatSky.skyAmbient.b > flatSky.skyAmbient.r); // a blue sky lights blue
    }

    void theCpuSkyIsTheRasterSky()
    {
        // The raster's table (bilinear, half floats) against the CPU's direct evaluation.
        const struct { float sun; glm::vec3 dir; } views[] = {
            {45.0f, {0.0f, 1.0f, 0.0f}}, {4.0f, {0.0f, 0.05f, 1.0f}}, {4.0f, {0.0f, 0.05f, -1.0f}}, {60.0f, {1.0f, 0.3f, 0.0f}}};
        for (const auto& v : views) {
            const RenderScene s = scene(v.sun);
            m_renderer->updateScene(s, RenderChangeAll);
            const glm::vec3 up = std::abs(v.dir.y) > 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
            // A narrow view: its centre's direction is v.dir.
            const glm::vec3 raster = centre(render(true, shapes::lookAt({0, 0, 0}, v.dir, up, 0.05f)));
            glm::vec3 sunDir, irradiance;
            AtmosphereSky::sun(s, &sunDir, &irradiance);
            const glm::vec3 cpu = AtmosphereSky::radiance(glm::normalize(v.dir), sunDir, irradiance, s.groundAmbient);
            qInfo("sun %.0f degrees, view (%.2f %.2f %.2f): raster %.4f %.4f %.4f, CPU %.4f %.4f %.4f", v.sun, v.dir.x, v.dir.y,
                  v.dir.z, raster.r, raster.g, raster.b, cpu.r, cpu.g, cpu.b);
            for (int k = 0; k < 3; ++k)
                QVERIFY2(std::abs(raster[k] - cpu[k]) <= 0.03f * cpu[k] + 1e-3f, "within 3%");
        }
    }

    void pathTracerLightsAFloorAsTheRasterDoes()
    {
        // A grey Lambert floor under the atmosphere alone (no light of the scene's: the sky's sun
        // is the stand-in 30 degrees up), seen from straight above. The raster's ambient term gives
        // albedo x the sky's cosine-weighted mean; the path tracer integrates the sky's map.
        RenderScene s;
        s.materials.push_back(shapes::lambert(glm::vec3(0.5f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 50.0f, 0);
        const RenderCamera camera = shapes::lookAt({0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0, 0, 1}, 0.5f);
        m_renderer->updateScene(s, RenderChangeAll);
        const std::vector<float> raster = render(true, camera);
        PathTraceSettings settings;
        settings.environmentMap = AtmosphereSky::environment(s);
        QVERIFY(settings.environmentMap);
        // The same sky again is the same map, not a new one; another sun, a new one.
        QCOMPARE(AtmosphereSky::environment(s).get(), settings.environmentMap.get());
        QVERIFY(AtmosphereSky::environment(scene(10.0f)).get() != settings.environmentMap.get());
        const std::vector<float> traced = pttest::render(s, camera, 16, 16, settings, 64).radianceImage();
        glm::dvec3 r(0.0), t(0.0);
        for (std::size_t i = 0; i < raster.size(); i += 4)
            r += glm::dvec3(raster[i], raster[i + 1], raster[i + 2]);
        for (std::size_t i = 0; i < traced.size(); i += 3)
            t += glm::dvec3(traced[i], traced[i + 1], traced[i + 2]);
        r /= double(raster.size() / 4);
        t /= double(traced.size() / 3);
        qInfo("floor under the atmosphere: raster %.4f %.4f %.4f, path traced (64 spp) %.4f %.4f %.4f", r.x, r.y, r.z, t.x, t.y,
              t.z);
        for (int k = 0; k < 3; ++k)
            QVERIFY2(std::abs(r[k] - t[k]) <= 0.03 * t[k], "within 3%");
    }

    void zenithIsBlue()
    {
        m_renderer->updateScene(scene(45.0f), RenderChangeAll);
        const glm::vec3 zenith = centre(render(true, shapes::lookAt({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0.3f)));
        qInfo("zenith with the sun 45 degrees up: %.4f %.4f %.4f", zenith.r, zenith.g, zenith.b);
        QVERIFY(zenith.b > 1.5f * zenith.r && zenith.b > zenith.g && zenith.r > 0.0f);
    }

    void lowSunReddensItsHorizon()
    {
        const glm::vec3 towardsHigh = horizon(60.0f, {0, 0, 1}), towardsLow = horizon(4.0f, {0, 0, 1}),
                        awayLow = horizon(4.0f, {0, 0, -1});
        qInfo("horizon towards the sun at 60 degrees %.4f %.4f %.4f, at 4 degrees %.4f %.4f %.4f; away from it %.4f %.4f %.4f",
              towardsHigh.r, towardsHigh.g, towardsHigh.b, towardsLow.r, towardsLow.g, towardsLow.b, awayLow.r, awayLow.g,
              awayLow.b);
        QVERIFY2(towardsLow.r / towardsLow.b > 1.5f * towardsHigh.r / towardsHigh.b, "a low sun reddens the horizon");
        QVERIFY2(towardsLow.r + towardsLow.g + towardsLow.b > 1.5f * (awayLow.r + awayLow.g + awayLow.b),
                 "haze scatters forward: the horizon under the sun is the brighter");
    }

    void tableIsGivenBackWhenOff()
    {
        auto targets = [&] { return m_renderer->memoryReport().rows[std::size_t(MemorySubsystem::RenderTargets)].gpuBytes; };
        const RenderCamera camera = shapes::lookAt({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 1.0f);
        render(false, camera);
        const std::size_t without = targets();
        render(true, camera);
        QCOMPARE(targets() - without, std::size_t(AtmospherePass::kLutWidth) * AtmospherePass::kLutHeight * 8);
        render(false, camera);
        QCOMPARE(targets(), without);
    }
};

QTEST_GUILESS_MAIN(AtmosphereTest)
#include "AtmosphereTest.moc"
