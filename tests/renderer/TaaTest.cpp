// Temporal anti-aliasing (TaaPass, RenderSettings::taa) on headless EGL. A black square turned
// 30 degrees against a white sky: a still view converges, over the 16 offsets of the jitter
// cycle, to within a third of the error of the plain image against a 4x4 supersampled reference (22% measured), and
// only the edges change; at render scale 1/2 the upscaler, over its 64-offset cycle, beats both
// the stretched half-size image and the native one and comes within a quarter of native TAA;
// a view that stops after moving converges as one that never moved; a first frame after a restart is the plain
// image; a bright square moving over black leaves no ghost behind, native or upscaled; no NaN;
// the history is given back when off. A still view's history is averaged exactly: a light a pixel
// and a half wide keeps its energy (the clipped, luma-weighted average kept a fifth of it), while
// an edit of the scene with the camera still shows at once.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "passes/TaaPass.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>

using namespace lucent;

class TaaTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    static constexpr int kSize = 64;
    const RenderCamera m_camera = shapes::lookAt({0.0f, 0.0f, 2.0f}, {0, 0, 0}, {0, 1, 0}, 0.8f);

    /// A flat square of emission `radiance` turned by `degrees` about the view axis, half size
    /// `half`, centred at `centre`, against a sky of radiance `sky`.
    static RenderScene square(float sky, float radiance, float degrees, float half, glm::vec2 centre = glm::vec2(0.0f))
    {
        RenderScene s;
        s.skyAmbient = s.groundAmbient = glm::vec3(sky);
        s.materials.push_back(shapes::emitter(glm::vec3(radiance)));
        const float a = glm::radians(degrees);
        const glm::vec3 u = half * glm::vec3(std::cos(a), std::sin(a), 0.0f), v = half * glm::vec3(-std::sin(a), std::cos(a), 0.0f);
        const glm::vec3 c(centre, 0.0f);
        shapes::addQuad(s, c - u - v, c + u - v, c + u + v, c - u + v, 0);
        return s;
    }

    /// Green channel of the linear image (rows bottom-up).
    std::vector<float> green(const std::vector<float>& rgba) const
    {
        std::vector<float> g(rgba.size() / 4);
        for (std::size_t i = 0; i < g.size(); ++i)
            g[i] = rgba[i * 4 + 1];
        return g;
    }

    /// Renders until the renderer has what it needs of this still view.
    std::vector<float> converged(bool taa)
    {
        m_renderer->settings().taa = taa;
        m_renderer->restartAccumulation();
        int frames = 0;
        do {
            m_renderer->render(m_camera, kSize, kSize);
            ++frames;
        } while (m_renderer->needsMoreFrames() && frames < 100);
        if (taa)
            qInfo("TAA converged after %d frames", frames);
        return green(m_renderer->readLinear());
    }

    /// Rows for a test run at render scale 1 and as the upscaler from 1/2.
    static void scaleRows()
    {
        QTest::addColumn<float>("scale");
        QTest::newRow("native") << 1.0f;
        QTest::newRow("upscaled from half") << 0.5f;
    }

    static double rmse(const std::vector<float>& a, const std::vector<float>& b)
    {
        double sum = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i)
            sum += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
        return std::sqrt(sum / double(a.size()));
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->settings().highlightSelection = false;
        m_renderer->updateScene(square(1.0f, 0.0f, 30.0f, 0.4f), RenderChangeAll);
    }

    /// Every test starts from the black square on white, TAA off, at render scale 1.
    void init()
    {
        m_renderer->settings().taa = false;
        m_renderer->settings().renderScale = 1.0f;
        m_renderer->updateScene(square(1.0f, 0.0f, 30.0f, 0.4f), RenderChangeAll);
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    /// The plain image at 4x4 the pixels, box-filtered down.
    std::vector<float> supersampled()
    {
        m_renderer->settings().taa = false;
        m_renderer->settings().renderScale = 1.0f;
        m_renderer->render(m_camera, kSize * 4, kSize * 4);
        const std::vector<float> fine = green(m_renderer->readLinear());
        std::vector<float> reference(std::size_t(kSize) * kSize, 0.0f);
        for (int y = 0; y < kSize * 4; ++y)
            for (int x = 0; x < kSize * 4; ++x)
                reference[std::size_t(y / 4) * kSize + x / 4] += fine[std::size_t(y) * kSize * 4 + x] / 16.0f;
        return reference;
    }

    void smallBrightLightKeepsItsEnergy()
    {
        // A square of radiance 50, a pixel and a half wide, on black: over the still view's
        // cycle TAA's image holds the light the supersampled one does.
        m_renderer->updateScene(square(0.0f, 50.0f, 10.0f, 0.02f, {0.11f, -0.07f}), RenderChangeAll);
        const std::vector<float> reference = supersampled(), taa = converged(true);
        double energyRef = 0.0, energyTaa = 0.0, peakTaa = 0.0;
        for (std::size_t i = 0; i < reference.size(); ++i) {
            energyRef += reference[i];
            energyTaa += taa[i];
            peakTaa = std::max(peakTaa, double(taa[i]));
        }
        qInfo("small light: energy of TAA's image %.3f against 4x4 supersampling's %.3f (%.1f%%), its brightest pixel %.2f",
              energyTaa, energyRef, 100.0 * energyTaa / energyRef, peakTaa);
        QVERIFY(energyRef > 10.0);
        QVERIFY2(std::abs(energyTaa - energyRef) < 0.05 * energyRef, "the light keeps its energy");
    }

    void anEditOnAStillViewShowsAtOnce()
    {
        // The camera stays, the square turns from black to white: the history is not exact
        // any more, so it is clipped to the new frame and the square is white at once.
        converged(true);
        m_renderer->editScene([](RenderScene& s) { s.materials[0] = shapes::emitter(glm::vec3(1.0f)); }, RenderChangeMaterials);
        m_renderer->render(m_camera, kSize, kSize);
        const std::vector<float> after = green(m_renderer->readLinear());
        const float centre = after[std::size_t(kSize / 2) * kSize + kSize / 2];
        qInfo("the square's centre the frame after it turned white: %.4f", centre);
        QVERIFY2(centre > 0.95f, "no ghost of the old colour");
    }

    void stillViewConvergesToSupersampling()
    {
        const std::vector<float> reference = supersampled();

        const std::vector<float> plain = converged(false), taa = converged(true);
        const double plainError = rmse(plain, reference), taaError = rmse(taa, reference);
        qInfo("RMSE against 4x4 supersampling: plain %.4f, TAA %.4f (%.0f%% of plain)", plainError, taaError,
              100.0 * taaError / plainError);
        QVERIFY(plainError > 0.02); // the edges alias
        QVERIFY2(taaError < 0.35 * plainError, "TAA cuts the aliasing error to a third at most");
        // Only the edges change: every pixel whose 3x3 neighbourhood in the reference is flat
        // (all black or all white) stays as it was.
        int flat = 0, changed = 0, nonFinite = 0;
        for (int y = 1; y + 1 < kSize; ++y)
            for (int x = 1; x + 1 < kSize; ++x) {
                float lo = 1.0f, hi = 0.0f;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const float r = reference[std::size_t(y + dy) * kSize + x + dx];
                        lo = std::min(lo, r);
                        hi = std::max(hi, r);
                    }
                const std::size_t i = std::size_t(y) * kSize + x;
                nonFinite += !std::isfinite(taa[i]);
                if (hi - lo < 1e-3f) {
                    ++flat;
                    changed += std::abs(taa[i] - plain[i]) > 1e-3f;
                }
            }
        QVERIFY(flat > kSize * kSize / 2);
        QCOMPARE(changed, 0);
        QCOMPARE(nonFinite, 0);
    }

    void upscalerReconstructsFromAQuarterOfThePixels()
    {
        const std::vector<float> reference = supersampled();
        const std::vector<float> plain = converged(false), native = converged(true);
        m_renderer->settings().renderScale = 0.5f;
        const std::vector<float> stretched = converged(false);
        QCOMPARE(stretched.size(), plain.size()); // the output keeps its size
        const std::vector<float> upscaled = converged(true);
        m_renderer->settings().renderScale = 1.0f;
        const double ePlain = rmse(plain, reference), eNative = rmse(native, reference),
                     eStretched = rmse(stretched, reference), eUp = rmse(upscaled, reference);
        qInfo("RMSE against 4x4 supersampling at 64x64: native %.4f, native TAA %.4f, 32x32 stretched %.4f, 32x32 "
              "upscaled over the 64-offset cycle %.4f", ePlain, eNative, eStretched, eUp);
        QVERIFY2(eUp < 0.6 * eStretched, "the upscaler recovers detail the stretched image lacks");
        QVERIFY2(eUp < ePlain, "and beats the native image's aliasing");
        // A still view's narrow kernel (sigma a quarter pixel) keeps the edges native TAA has
        // (measured 1.04x; 1.63x with the moving view's kernel of half a pixel).
        QVERIFY2(eUp < 1.25 * eNative, "as sharp as native TAA, nearly");
        int nonFinite = 0;
        for (float v : upscaled)
            nonFinite += !std::isfinite(v);
        QCOMPARE(nonFinite, 0);
    }

    void aViewThatStopsConvergesAsOneThatNeverMoved_data() { scaleRows(); }

    void aViewThatStopsConvergesAsOneThatNeverMoved()
    {
        // What a user does: orbit, stop, wait. The frames drawn while the camera moved are
        // clipped and luma weighted; once it stops, the still view's exact average must not
        // keep them, or the image stays as blurred as the motion made it.
        QFETCH(float, scale);
        const std::vector<float> reference = supersampled();
        m_renderer->settings().renderScale = scale;
        const std::vector<float> fresh = converged(true);
        m_renderer->restartAccumulation();
        for (int f = 0; f < 24; ++f) {
            const float x = 0.01f * float(24 - f);
            m_renderer->render(shapes::lookAt({x, 0.0f, 2.0f}, {x, 0, 0}, {0, 1, 0}, 0.8f), kSize, kSize);
        }
        int frames = 0;
        do {
            m_renderer->render(m_camera, kSize, kSize);
            ++frames;
        } while (m_renderer->needsMoreFrames() && frames < 200);
        const std::vector<float> stopped = green(m_renderer->readLinear());
        m_renderer->settings().renderScale = 1.0f;
        const double eFresh = rmse(fresh, reference), eStopped = rmse(stopped, reference);
        qInfo("render scale %.2f, RMSE against 4x4 supersampling: still from the start %.4f, still after moving %.4f "
              "(%d still frames), between the two %.4f", scale, eFresh, eStopped, frames, rmse(fresh, stopped));
        // The motion's history counts as one frame of the 17 the native average ends with
        // (measured 1.11x; 1.53x when it kept its whole weight), one of the upscaler's ~64.
        QVERIFY2(eStopped < 1.15 * eFresh, "the motion's frames do not stay in the still view's average");
    }

    void firstFrameAfterARestartIsThePlainImage()
    {
        m_renderer->settings().taa = false;
        m_renderer->render(m_camera, kSize, kSize);
        const std::vector<float> plain = m_renderer->readLinear();
        m_renderer->settings().taa = true;
        m_renderer->restartAccumulation();
        m_renderer->render(m_camera, kSize, kSize);
        QVERIFY(m_renderer->needsMoreFrames()); // 15 more offsets to draw
        const std::vector<float> first = m_renderer->readLinear();
        QCOMPARE(rmse(first, plain), 0.0);
    }

    void movingSquareLeavesNoGhost_data() { scaleRows(); }

    void movingSquareLeavesNoGhost()
    {
        QFETCH(float, scale);
        m_renderer->settings().renderScale = scale;
        // A bright square sliding right over black, 3 pixels a frame, for 12 frames.
        m_renderer->updateScene(square(0.0f, 1.0f, 0.0f, 0.15f), RenderChangeAll);
        m_renderer->settings().taa = true;
        m_renderer->restartAccumulation();
        const float pixel = 2.0f * std::tan(0.4f) * 2.0f / kSize; // metres per pixel at z = 0
        for (int f = 0; f < 12; ++f) {
            const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3((float(f) * 3.0f - 18.0f) * pixel, 0.0f, 0.0f));
            m_renderer->editScene([&](RenderScene& s) { s.instances[0].world = world; }, RenderChangeInstances);
            m_renderer->render(m_camera, kSize, kSize);
        }
        const std::vector<float> img = green(m_renderer->readLinear());
        // Where the square was 6 frames ago (18 pixels left) and is no more, it is black again;
        // the square itself is lit.
        const float half = 0.15f / pixel, now = kSize / 2.0f + 15.0f;
        double ghost = 0.0, inside = 0.0;
        int nGhost = 0, nInside = 0;
        for (int y = int(kSize / 2 - half + 2); y < int(kSize / 2 + half - 2); ++y)
            for (int x = 0; x < kSize; ++x) {
                const float centre = x + 0.5f;
                if (centre < now - half - 2.0f && centre > now - 18.0f - half + 2.0f) {
                    ghost = std::max(ghost, double(img[std::size_t(y) * kSize + x]));
                    ++nGhost;
                } else if (centre > now - half + 2.0f && centre < now + half - 2.0f) {
                    inside += img[std::size_t(y) * kSize + x];
                    ++nInside;
                }
            }
        qInfo("moving square at render scale %.2f: brightest pixel of its trail %.4f over %d pixels; inside it %.4f",
              m_renderer->settings().renderScale, ghost, nGhost, inside / nInside);
        QVERIFY(nGhost > 50 && nInside > 20);
        QVERIFY2(ghost < 0.05, "no ghost where the square was");
        QVERIFY2(inside / nInside > 0.9, "the square keeps its brightness while it moves");
        m_renderer->settings().renderScale = 1.0f;
        m_renderer->updateScene(square(1.0f, 0.0f, 30.0f, 0.4f), RenderChangeAll);
    }

    void historyIsGivenBackWhenOff()
    {
        auto targets = [&] { return m_renderer->memoryReport().rows[std::size_t(MemorySubsystem::RenderTargets)].gpuBytes; };
        m_renderer->settings().taa = false;
        m_renderer->render(m_camera, kSize, kSize);
        const std::size_t without = targets();
        m_renderer->settings().taa = true;
        m_renderer->render(m_camera, kSize, kSize);
        QCOMPARE(targets() - without, std::size_t(kSize) * kSize * 8 * 2); // two RGBA16F images
        m_renderer->settings().taa = false;
        m_renderer->render(m_camera, kSize, kSize);
        QCOMPARE(targets(), without);
    }
};

QTEST_GUILESS_MAIN(TaaTest)
#include "TaaTest.moc"
