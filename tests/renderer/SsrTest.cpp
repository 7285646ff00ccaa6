// Screen-space reflections (SsrPass, RenderSettings::ssr) on headless EGL. A red glowing box
// stands on a mirror-like metal floor under a blue sky: with SSR the floor where the box's
// mirror image falls turns red, the floor beside it that mirrors the sky keeps the sky's
// reflection, a rough floor does not change at all, no pixel turns NaN, and the copy of the lit
// image it reads is given back when SSR is off. A thin glowing rod far along the floor: the
// hierarchical march finds its reflection on every pixel of the floor that mirrors it, where the
// linear march steps over it on some.
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "gl/Texture.h"
#include "scene/RenderSceneShapes.h"

#include <QTest>

#include <cmath>
#include <memory>

using namespace lucent;

class SsrTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;
    static constexpr int kWidth = 160, kHeight = 120;
    const RenderCamera m_camera = shapes::lookAt({0.0f, 1.2f, 3.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 0.9f);

    static RenderScene scene(float floorRoughness)
    {
        RenderScene s;
        s.skyAmbient = glm::vec3(0.2f, 0.3f, 0.8f);
        s.groundAmbient = glm::vec3(0.05f);
        s.materials.push_back(shapes::plainMaterial(glm::vec3(0.9f), 1.0f, floorRoughness));
        s.materials.push_back(shapes::emitter(glm::vec3(3.0f, 0.1f, 0.1f)));
        shapes::addSquare(s, glm::vec3(0.0f), {0, 1, 0}, 4.0f, 0);
        shapes::addBox(s, {-0.5f, 0.0f, -0.5f}, {0.5f, 0.8f, 0.5f}, 1, false);
        return s;
    }

    std::vector<float> render(bool ssr)
    {
        m_renderer->settings().ssr = ssr;
        m_renderer->render(m_camera, kWidth, kHeight);
        return m_renderer->readLinear();
    }

    /// Mean (r, g, b) over the pixels the world points a + s*u + t*v (s, t in [0, 1]) project to.
    glm::vec3 meanOver(const std::vector<float>& img, glm::vec3 a, glm::vec3 u, glm::vec3 v) const
    {
        glm::vec3 sum(0.0f);
        int n = 0;
        const glm::mat4 vp = m_renderer->viewProj();
        for (int i = 0; i < 12; ++i)
            for (int j = 0; j < 12; ++j) {
                const glm::vec4 c = vp * glm::vec4(a + (i + 0.5f) / 12.0f * u + (j + 0.5f) / 12.0f * v, 1.0f);
                const int x = int((c.x / c.w * 0.5f + 0.5f) * kWidth), y = int((c.y / c.w * 0.5f + 0.5f) * kHeight);
                if (x < 0 || y < 0 || x >= kWidth || y >= kHeight)
                    continue;
                const float* p = &img[(std::size_t(y) * kWidth + x) * 4];
                sum += glm::vec3(p[0], p[1], p[2]);
                ++n;
            }
        return n ? sum / float(n) : glm::vec3(-1.0f);
    }

private slots:
    void initTestCase()
    {
        m_context = std::make_unique<EglContext>();
        m_renderer = std::make_unique<Renderer>(findShaderRoot());
        m_renderer->settings().highlightSelection = false;
        m_renderer->settings().shadows = false;
    }

    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void glossyFloorMirrorsTheBox()
    {
        m_renderer->updateScene(scene(0.05f), RenderChangeAll);
        const std::vector<float> off = render(false), on = render(true);
        // The box's front face mirrored in the floor (y -> -y): where the camera sees its
        // reflection. A strip of it away from the box's foot and sides.
        const glm::vec3 a{-0.3f, -0.6f, 0.5f}, u{0.6f, 0.0f, 0.0f}, v{0.0f, 0.4f, 0.0f};
        const glm::vec3 mirrorOff = meanOver(off, a, u, v), mirrorOn = meanOver(on, a, u, v);
        // The floor well to the side, whose mirror rays go to the sky.
        const glm::vec3 b{0.7f, 0.0f, 1.2f}, w{0.2f, 0.0f, 0.0f}, d{0.0f, 0.0f, 0.4f};
        const glm::vec3 sideOff = meanOver(off, b, w, d), sideOn = meanOver(on, b, w, d);
        qInfo("mirrored box on the floor: (%.3f %.3f %.3f) -> (%.3f %.3f %.3f)", mirrorOff.r, mirrorOff.g, mirrorOff.b,
              mirrorOn.r, mirrorOn.g, mirrorOn.b);
        qInfo("floor mirroring the sky: (%.3f %.3f %.3f) -> (%.3f %.3f %.3f)", sideOff.r, sideOff.g, sideOff.b, sideOn.r,
              sideOn.g, sideOn.b);
        QVERIFY(mirrorOff.r >= 0.0f && sideOff.r >= 0.0f);
        QVERIFY2(mirrorOn.r > mirrorOff.r + 0.5f, "the box's red shows in the floor");
        QVERIFY2(mirrorOn.b < mirrorOff.b, "in place of the sky's blue");
        for (int k = 0; k < 3; ++k)
            QVERIFY2(std::abs(sideOn[k] - sideOff[k]) <= 0.02f * sideOff[k] + 1e-3f, "the sky's reflection stays");
        int nonFinite = 0;
        for (float f : on)
            nonFinite += !std::isfinite(f);
        QCOMPARE(nonFinite, 0);
    }

    void roughFloorIsUnchanged()
    {
        m_renderer->updateScene(scene(0.9f), RenderChangeAll);
        const std::vector<float> off = render(false), on = render(true);
        QVERIFY(on == off);
    }

    void thinRodIsFoundByTheHierarchicalMarch()
    {
        // A glowing rod 8 cm thick, 0.5 m above the mirror floor, 7 m from the camera: about a
        // pixel and a half tall on screen. The floor pixels that mirror it (under its mirror
        // image, y -> -y) should all show its red.
        RenderScene s = scene(0.05f);
        s.instances.clear();
        s.meshes.clear();
        s.primitives.clear();
        s.vertices.clear();
        s.indices.clear();
        shapes::addSquare(s, glm::vec3(0.0f, 0.0f, -2.0f), {0, 1, 0}, 6.0f, 0);
        shapes::addBox(s, {-1.0f, 0.46f, -4.04f}, {1.0f, 0.54f, -3.96f}, 1, false);
        m_renderer->updateScene(s, RenderChangeAll);
        auto mirrored = [&](bool hierarchical) {
            m_renderer->settings().ssrHierarchical = hierarchical;
            const std::vector<float> img = render(true);
            // The floor pixels under the rod's mirror image, its middle 1.2 m.
            int red = 0, n = 0;
            const glm::mat4 vp = m_renderer->viewProj();
            std::vector<int> seen(std::size_t(kWidth) * kHeight, 0);
            for (int i = 0; i < 64; ++i) {
                const glm::vec4 c = vp * glm::vec4(-0.6f + 1.2f * (i + 0.5f) / 64.0f, -0.5f, -4.0f, 1.0f);
                const int x = int((c.x / c.w * 0.5f + 0.5f) * kWidth), y = int((c.y / c.w * 0.5f + 0.5f) * kHeight);
                if (x < 0 || y < 0 || x >= kWidth || y >= kHeight || seen[std::size_t(y) * kWidth + x]++)
                    continue;
                ++n;
                red += img[(std::size_t(y) * kWidth + x) * 4] > 1.0f;
            }
            return std::pair<int, int>(red, n);
        };
        const auto [hierarchicalRed, n] = mirrored(true);
        const auto [linearRed, n2] = mirrored(false);
        m_renderer->settings().ssrHierarchical = true;
        qInfo("floor pixels mirroring the thin rod that show it: hierarchical %d of %d, linear %d of %d", hierarchicalRed, n,
              linearRed, n2);
        QVERIFY(n >= 20);
        QVERIFY2(hierarchicalRed >= n * 9 / 10, "the hierarchical march sees every pixel the ray crosses");
        QVERIFY2(linearRed < hierarchicalRed, "the linear march steps over the rod on some pixels");
    }

    void copyIsGivenBackWhenOff()
    {
        auto targets = [&] { return m_renderer->memoryReport().rows[std::size_t(MemorySubsystem::RenderTargets)].gpuBytes; };
        render(false);
        const std::size_t without = targets();
        render(true);
        // One RGBA16F image and the nearest-depth pyramid (R32F, every level).
        QCOMPARE(targets() - without, std::size_t(kWidth) * kHeight * 8 +
                                          gl::Texture::storageBytes(GL_TEXTURE_2D, GL_R32F, kWidth, kHeight, 1, 0));
        render(false);
        QCOMPARE(targets(), without);
    }
};

QTEST_GUILESS_MAIN(SsrTest)
#include "SsrTest.moc"
