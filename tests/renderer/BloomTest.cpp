// Bloom (BloomPass, RenderSettings::bloom) on headless EGL: a small bright emitter on a dim wall
// glows into the wall around it and nowhere far away, only ever brightening; light below the
// threshold does not bloom; the linear image the metrics read is untouched; the chain's memory
// is given back when bloom is turned off.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <cmath>
#include <memory>

using namespace lucent;

class BloomTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    static constexpr int kSize = 128;

    /// A dim grey wall with a 10 cm square of radiance 50 in its middle, seen from 2 m.
    RenderScene scene() const
    {
        RenderScene s; // the default sky lights the wall
        s.materials.push_back(shapes::lambert(glm::vec3(0.3f)));
        s.materials.push_back(shapes::emitter(glm::vec3(50.0f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 0, 1}, 2.0f, 0);
        shapes::addSquare(s, {0.0f, 0.0f, 0.01f}, {0, 0, 1}, 0.05f, 1);
        return s;
    }

    std::vector<std::uint8_t> display(bool bloom, float threshold = RenderSettings{}.bloomThreshold,
                                      std::vector<float>* linear = nullptr)
    {
        m_renderer->settings().bloom = bloom;
        m_renderer->settings().bloomThreshold = threshold;
        m_renderer->render(shapes::lookAt({0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 0.8f), kSize, kSize);
        if (linear)
            *linear = m_renderer->readLinear();
        return m_renderer->readDisplay();
    }

    /// Mean green level over the pixels whose distance from the centre lies in [r0, r1).
    static double ringMean(const std::vector<std::uint8_t>& px, double r0, double r1)
    {
        double sum = 0.0;
        int n = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double r = std::hypot(x + 0.5 - kSize / 2.0, y + 0.5 - kSize / 2.0);
                if (r >= r0 && r < r1) {
                    sum += px[(std::size_t(y) * kSize + x) * 4 + 1];
                    ++n;
                }
            }
        return sum / n;
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->settings().highlightSelection = false;
        m_renderer->updateScene(scene(), RenderChangeAll);
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void brightLightGlowsIntoItsSurroundings()
    {
        std::vector<float> linearOff, linearOn;
        const std::vector<std::uint8_t> off = display(false, 1.0f, &linearOff), on = display(true, 1.0f, &linearOn);
        // The emitter is about 7 pixels across (10 cm at 2 m, 0.8 rad over 128 pixels).
        // The glow falls off with distance: the gain over each ring of the wall, nearest first.
        const double rings[5] = {6.0, 14.0, 30.0, 50.0, 64.0};
        double gain[4];
        for (int i = 0; i < 4; ++i) {
            gain[i] = ringMean(on, rings[i], rings[i + 1]) - ringMean(off, rings[i], rings[i + 1]);
            qInfo("wall %.0f-%.0f px from the light: %.1f -> %.1f (8-bit sRGB)", rings[i], rings[i + 1],
                  ringMean(off, rings[i], rings[i + 1]), ringMean(on, rings[i], rings[i + 1]));
        }
        QVERIFY2(gain[0] > 100.0, "the wall beside the light glows");
        for (int i = 0; i + 1 < 4; ++i)
            QVERIFY2(gain[i] > gain[i + 1], "the glow falls off with distance");
        QVERIFY2(gain[0] > 5.0 * gain[3], "most of it stays near the light");
        int darker = 0;
        for (std::size_t i = 0; i < on.size(); ++i)
            darker += on[i] + 1 < off[i];
        QCOMPARE(darker, 0); // bloom only adds light
        // The linear image (what the error metrics and EXR files read) is the same either way.
        QVERIFY(linearOn == linearOff);
    }

    void lightBelowTheThresholdDoesNotBloom()
    {
        const std::vector<std::uint8_t> off = display(false), on = display(true, 100.0f);
        int changed = 0;
        for (std::size_t i = 0; i < on.size(); ++i)
            changed += std::abs(int(on[i]) - int(off[i])) > 1;
        QCOMPARE(changed, 0);
    }

    void chainFollowsTheImageAndIsGivenBack()
    {
        auto targets = [&] { return m_renderer->memoryReport().rows[std::size_t(MemorySubsystem::RenderTargets)].gpuBytes; };
        display(false);
        const std::size_t without = targets();
        display(true);
        const std::size_t with = targets();
        // Levels of 64, 32, 16, 8, 4, 2 pixels a side, RGBA16F: 8 bytes a texel.
        std::size_t chain = 0;
        for (int s = kSize / 2; s >= 2; s /= 2)
            chain += std::size_t(s) * s * 8;
        QCOMPARE(with - without, chain);
        display(false);
        QCOMPARE(targets(), without);
    }
};

QTEST_GUILESS_MAIN(BloomTest)
#include "BloomTest.moc"
