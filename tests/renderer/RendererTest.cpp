// The raster path on a headless EGL context (Mesa llvmpipe in CI): physically meaningful
// radiance for known set-ups, shadows, the default scene against its reference image, and
// readable shader errors.
#include "ImageFile.h"
#include "Renderer.h"
#include "passes/GbufferPass.h"
#include "passes/ShadowCubePass.h"
#include "ShaderRoot.h"
#include "cli/HeadlessRender.h"
#include "context/EglContext.h"
#include "document/DefaultScene.h"
#include "document/MeshShapes.h"
#include "document/RenderSceneBuilder.h"

#include <QDir>
#include <QScopeGuard>
#include <QTemporaryDir>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <fstream>
#include <memory>

using namespace lucent;

namespace {

/// A 4 x 4 grey (albedo 0.5, roughness 1) floor at y = 0 and optional extras.
Scene floorScene()
{
    Scene s;
    Material grey;
    grey.name = "grey";
    grey.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    grey.metallicFactor = 0.0f;
    grey.roughnessFactor = 1.0f;
    s.materials.push_back(grey);
    Primitive floor = shapes::plane({4.0f, 4.0f});
    floor.material = 0;
    s.meshes.push_back(Mesh{"floor", {floor}});
    Node n;
    n.id = s.nextNodeId++;
    n.name = "floor";
    n.mesh = 0;
    s.nodes[n.id] = n;
    s.roots.push_back(n.id);
    return s;
}

NodeId addNode(Scene& s, const char* name, glm::vec3 t, glm::quat r = glm::quat(1, 0, 0, 0))
{
    Node n;
    n.id = s.nextNodeId++;
    n.name = name;
    n.transform.translation = t;
    n.transform.rotation = r;
    s.nodes[n.id] = n;
    s.roots.push_back(n.id);
    return n.id;
}

/// A scene with a light of its own gets no default sun: a black light keeps it unlit.
void addBlackLight(Scene& s)
{
    s.lights.push_back(Light{"black", Light::Type::Point, glm::vec3(0.0f), 0.0f});
    s.nodes[addNode(s, "black", {0, 1, 0})].light = int(s.lights.size()) - 1;
}

/// Orthographic camera 5 units above the origin looking down, covering [-2, 2] in x and z.
RenderCamera topCamera()
{
    RenderCamera c;
    c.orthographic = true;
    c.ymag = 2.0f;
    c.znear = 0.1f;
    c.zfar = 10.0f;
    c.view = glm::lookAt(glm::vec3(0, 5, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    return c;
}

} // namespace

class RendererTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;

    static constexpr int kSize = 81;

    /// Linear radiance at world point (x, 0, z) of the last top-camera frame.
    float radianceAt(const std::vector<float>& img, float x, float z, glm::vec3* worldOut = nullptr)
    {
        int ix = int((x + 2.0f) / 4.0f * kSize);
        int iy = int((z + 2.0f) / 4.0f * kSize); // image up (row kSize-1) is -z
        iy = kSize - 1 - iy;
        if (worldOut)
            *worldOut = glm::vec3((ix + 0.5f) / kSize * 4.0f - 2.0f, 0.0f, 2.0f - (iy + 0.5f) / kSize * 4.0f);
        return img[(std::size_t(iy) * kSize + ix) * 4 + 1];
    }

    std::vector<float> renderTop(const Scene& s)
    {
        RenderScene rs = RenderSceneBuilder::build(s);
        rs.skyAmbient = rs.groundAmbient = glm::vec3(0.0f);
        m_renderer->updateScene(rs, RenderChangeAll);
        m_renderer->render(topCamera(), kSize, kSize);
        return m_renderer->readLinear();
    }

    /// A 1 cd point light 1 m above the 0.5-albedo floor: L = 0.5 / pi * cos(theta) / d^2
    /// at each floor point, within `tolerance` (relative).
    void checkPointLitFloor(Scene s, const std::vector<glm::vec2>& points, float tolerance)
    {
        s.lights.push_back(Light{"bulb", Light::Type::Point, glm::vec3(1.0f), 1.0f});
        s.nodes[addNode(s, "bulb", {0, 1, 0})].light = 0;
        std::vector<float> img = renderTop(s);
        for (glm::vec2 p : points) {
            glm::vec3 w;
            float got = radianceAt(img, p.x, p.y, &w);
            float d = glm::length(glm::vec3(0, 1, 0) - w);
            float expected = 0.5f / 3.14159265f * (1.0f / d) / (d * d);
            qInfo("at (%.2f, %.2f): %.5f, Lambert %.5f", w.x, w.z, got, expected);
            QVERIFY2(std::abs(got - expected) < tolerance * expected, qPrintable(QString("%1 vs %2").arg(got).arg(expected)));
        }
    }

private slots:
    void initTestCase()
    {
        try {
            m_context = std::make_unique<EglContext>();
            m_renderer = std::make_unique<Renderer>(findShaderRoot());
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        m_renderer->settings().vxgi = false; // the raster path alone (VxgiTest covers VXGI)
        qInfo("GL: %s", m_context->description().c_str());
    }

    void pointLightGivesInverseSquareLambertRadiance()
    {
        // GGX adds a little specular and Fresnel takes a little diffuse: within 5% of Lambert.
        checkPointLitFloor(floorScene(), {{0, 0}, {1, 0}, {0, -1.5f}, {1.2f, 1.2f}}, 0.05f);
    }

    void zeroSpecularIsExactlyLambert()
    {
        // KHR_materials_specular with factor 0 leaves a pure Lambert floor, exact to half-float
        // precision (the comparison PEERS.md prescribes against Cycles' Diffuse BSDF).
        Scene s = floorScene();
        s.materials[0].specular = MaterialSpecular{0.0f};
        checkPointLitFloor(s, {{0, 0}, {1, 0}, {1.2f, 1.2f}}, 0.005f);
    }

    void unlitShowsTheBaseColour()
    {
        Scene s = floorScene();
        s.materials[0].unlit = true;
        s.materials[0].baseColorFactor = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f);
        s.lights.push_back(Light{"bulb", Light::Type::Point, glm::vec3(1.0f), 50.0f});
        s.nodes[addNode(s, "bulb", {0, 1, 0})].light = 0;
        std::vector<float> img = renderTop(s);
        std::size_t c = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
        QVERIFY(std::abs(img[c] - 0.2f) < 1e-3f && std::abs(img[c + 1] - 0.4f) < 1e-3f && std::abs(img[c + 2] - 0.6f) < 1e-3f);
    }

    void primitiveWithoutMaterialDrawsTheGltfDefault()
    {
        // The floor with no material, beside an unlit red one in the table (what the first row
        // of the table used to lend it): it must look as glTF's default material does, here given
        // explicitly (white, metallic 1, roughness 1), under a point light and the sky.
        Scene none = floorScene();
        none.materials[0].unlit = true;
        none.materials[0].baseColorFactor = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
        none.meshes[0].primitives[0].material = -1;
        Scene explicitDefault = floorScene();
        explicitDefault.materials[0] = Material{};
        for (Scene* s : {&none, &explicitDefault}) {
            s->lights.push_back(Light{"bulb", Light::Type::Point, glm::vec3(1.0f), 5.0f});
            s->nodes[addNode(*s, "bulb", {0, 1, 0})].light = 0;
        }
        const std::vector<float> a = renderTop(none), b = renderTop(explicitDefault);
        const std::size_t c = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
        qInfo("floor centre without a material: %.4f %.4f %.4f; with glTF's default given: %.4f %.4f %.4f", a[c], a[c + 1],
              a[c + 2], b[c], b[c + 1], b[c + 2]);
        QVERIFY(b[c + 1] > 0.01f);
        QVERIFY(a == b);
    }

    void pointLightCastsCubeShadow_data()
    {
        QTest::addColumn<bool>("layered");
        QTest::addColumn<bool>("rayTraced");
        QTest::newRow("one draw per light (ARB_shader_viewport_layer_array)") << true << false;
        QTest::newRow("one draw per face (fallback)") << false << false;
        QTest::newRow("ray traced through the BVH") << false << true;
    }
    void pointLightCastsCubeShadow()
    {
        QFETCH(bool, layered);
        QFETCH(bool, rayTraced);
        m_renderer->pointShadows().setLayered(layered);
        if (layered && !m_renderer->pointShadows().layered())
            QSKIP("no ARB_shader_viewport_layer_array here");
        m_renderer->settings().rayTracedShadows = rayTraced;
        auto restore = qScopeGuard([&] { m_renderer->settings().rayTracedShadows = false; });
        // A 1 cd bulb 0.5 m above the floor and a wall 0.6 m high at x = 0.5 beside it: the
        // floor beyond the wall (x > 0.53) is in its shadow, on the near side it is lit as the
        // inverse-square law says. Far points lie on other faces of the bulb's cube (+x, -x).
        Scene s = floorScene();
        Primitive wall = shapes::box(glm::vec3(0.04f, 0.6f, 3.0f));
        wall.material = 0;
        s.meshes.push_back(Mesh{"wall", {wall}});
        s.nodes[addNode(s, "wall", {0.5f, 0.3f, 0})].mesh = 1;
        s.lights.push_back(Light{"bulb", Light::Type::Point, glm::vec3(1.0f), 1.0f});
        s.nodes[addNode(s, "bulb", {0, 0.5f, 0})].light = 0;
        std::vector<float> img = renderTop(s);
        for (glm::vec2 p : {glm::vec2(-1.0f, 0.0f), glm::vec2(-0.6f, 0.8f), glm::vec2(0.2f, -1.2f)}) {
            glm::vec3 w;
            const float got = radianceAt(img, p.x, p.y, &w);
            const float d = glm::length(glm::vec3(0, 0.5f, 0) - w);
            const float expected = 0.5f / 3.14159265f * (0.5f / d) / (d * d);
            QVERIFY2(std::abs(got / expected - 1.0f) < 0.05f,
                     qPrintable(QStringLiteral("lit (%1, %2): %3 for %4").arg(p.x).arg(p.y).arg(got).arg(expected)));
        }
        for (glm::vec2 p : {glm::vec2(1.2f, 0.0f), glm::vec2(1.5f, 0.6f), glm::vec2(0.9f, -1.0f)}) {
            const float got = radianceAt(img, p.x, p.y);
            QVERIFY2(got < 1e-3f, qPrintable(QStringLiteral("shadowed (%1, %2): %3").arg(p.x).arg(p.y).arg(got)));
        }
        // Without shadows the same points are lit.
        m_renderer->settings().shadows = false;
        img = renderTop(s);
        m_renderer->settings().shadows = true;
        QVERIFY(radianceAt(img, 1.2f, 0.0f) > 0.01f);
        m_renderer->pointShadows().setLayered(m_renderer->capabilities().viewportLayerArray);
    }

    void directionalLightShadows_data()
    {
        QTest::addColumn<bool>("rayTraced");
        QTest::newRow("shadow map") << false;
        QTest::newRow("ray traced through the BVH") << true;
    }
    void directionalLightShadows()
    {
        QFETCH(bool, rayTraced);
        m_renderer->settings().rayTracedShadows = rayTraced;
        auto restore = qScopeGuard([&] { m_renderer->settings().rayTracedShadows = false; });
        // A box floating 1 m up; a sun at 45 degrees casts its shadow 1 m towards +x.
        Scene s = floorScene();
        Primitive box = shapes::box(glm::vec3(0.5f));
        box.material = 0;
        s.meshes.push_back(Mesh{"box", {box}});
        s.nodes[addNode(s, "box", {0, 1, 0})].mesh = 1;
        s.lights.push_back(Light{"sun", Light::Type::Directional, glm::vec3(1.0f), 3.14159265f});
        glm::vec3 dir = glm::normalize(glm::vec3(1, -1, 0));
        s.nodes[addNode(s, "sun", {0, 5, 0}, glm::quatLookAtRH(dir, glm::vec3(0, 0, 1)))].light = 0;
        std::vector<float> img = renderTop(s);
        float lit = radianceAt(img, -1.0f, 0.0f);
        float shadowed = radianceAt(img, 1.0f, 0.0f);
        qInfo("lit %.4f, shadowed %.4f", lit, shadowed);
        // E = pi * cos 45; L = 0.5 / pi * E = 0.354 (plus a little GGX).
        QVERIFY(std::abs(lit - 0.3536f) < 0.05f * 0.3536f);
        QVERIFY(shadowed < 0.05f * lit);
        m_renderer->settings().shadows = false;
        img = renderTop(s);
        m_renderer->settings().shadows = true;
        QVERIFY(radianceAt(img, 1.0f, 0.0f) > 0.9f * lit);
    }

    void sceneWithoutLightsGetsADefaultSun()
    {
        Scene s = floorScene();
        RenderScene rs = RenderSceneBuilder::build(s);
        QVERIFY(rs.defaultLight);
        QCOMPARE(rs.lights.size(), std::size_t(1));
        QCOMPARE(int(rs.lights[0].positionType.w), LIGHT_DIRECTIONAL);
        QVERIFY(rs.lights[0].directionRange.y < -0.5f); // shines down
        std::vector<float> img = renderTop(s);
        QVERIFY(radianceAt(img, 0.0f, 0.0f) > 0.3f); // 3 lux on albedo 0.5: about 0.4
        // A scene with a light of its own keeps just that light.
        s.lights.push_back(Light{"bulb", Light::Type::Point, glm::vec3(1.0f), 1.0f});
        s.nodes[addNode(s, "bulb", {0, 1, 0})].light = 0;
        rs = RenderSceneBuilder::build(s);
        QVERIFY(!rs.defaultLight);
        QCOMPARE(rs.lights.size(), std::size_t(1));
        QCOMPARE(int(rs.lights[0].positionType.w), LIGHT_POINT);
    }

    void vertexColorMultipliesBaseColor()
    {
        Scene s = floorScene();
        Primitive& floor = s.meshes[0].primitives[0];
        floor.colors0.assign(floor.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
        std::vector<float> img = renderTop(s); // lit by the default sun
        std::size_t c = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
        QVERIFY2(img[c] > 0.2f, qPrintable(QString::number(img[c])));
        // Green and blue keep only the uncoloured dielectric specular (F0 = 0.04).
        QVERIFY(img[c + 1] < 0.05f * img[c]);
        QVERIFY(img[c + 2] < 0.05f * img[c]);
    }

    void triangleEdgesDoNotShowOnTexturedSurfaces()
    {
        // A mipmapped checker floor seen at a slant, as one quad of two triangles and as the same
        // quad cut into 8 x 8 of them: the triangles' edges must not show. The texture lookups'
        // derivatives come from each 2x2 pixel quad; where a quad straddles an edge, a lookup in a
        // branch (if the material has the texture) took its level of detail from the helper
        // pixels' unset coordinates on llvmpipe, and every edge showed as a row of blurred dashes
        // (the built-in scene's floor, along its diagonal).
        auto checker = std::make_shared<ImagePixels>();
        checker->width = checker->height = 64;
        checker->rgba.resize(64 * 64 * 4);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const std::uint8_t v = ((x / 8) + (y / 8)) % 2 ? 40 : 230;
                std::uint8_t* t = &checker->rgba[std::size_t(y * 64 + x) * 4];
                t[0] = t[1] = t[2] = v;
                t[3] = 255;
            }
        auto floorOf = [&](int cuts) {
            // Lit by the sky alone (a black light keeps the default sun out): no shadow map,
            // whose acne on a floor drawn as other triangles would differ by a pixel or two.
            Scene s = floorScene();
            addBlackLight(s);
            Image img;
            img.pixels = checker;
            s.images.push_back(img);
            s.samplers.push_back(Sampler{9729, 9987, 10497, 10497}); // linear, trilinear, repeat
            s.textures.push_back(Texture{"checker", 0, 0});
            s.materials[0].baseColorFactor = glm::vec4(1.0f);
            s.materials[0].baseColorTexture = TextureRef{0, 0};
            s.materials[0].emissiveFactor = glm::vec3(0.3f);
            s.materials[0].emissiveTexture = TextureRef{0, 0};
            Primitive grid;
            for (int j = 0; j < cuts; ++j)
                for (int i = 0; i < cuts; ++i) {
                    const auto base = std::uint32_t(grid.positions.size());
                    for (glm::vec2 c : {glm::vec2(i, j), glm::vec2(i + 1, j), glm::vec2(i + 1, j + 1), glm::vec2(i, j + 1)}) {
                        c /= float(cuts);
                        grid.positions.push_back({4.0f * c.x - 2.0f, 0.0f, 2.0f - 4.0f * c.y});
                        grid.normals.push_back({0.0f, 1.0f, 0.0f});
                        grid.texcoords0.push_back(glm::vec2(c.x, 1.0f - c.y) * 6.0f);
                    }
                    grid.indices.insert(grid.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
                }
            grid.material = 0;
            s.meshes[0].primitives[0] = grid;
            RenderScene rs = RenderSceneBuilder::build(s);
            rs.skyAmbient = rs.groundAmbient = glm::vec3(0.6f);
            m_renderer->updateScene(rs, RenderChangeAll);
            RenderCamera c;
            c.yfov = 0.8f;
            c.view = glm::lookAt(glm::vec3(0.3f, 0.6f, 2.4f), glm::vec3(0.0f, 0.0f, -0.6f), glm::vec3(0, 1, 0));
            m_renderer->render(c, 160, 120);
            return m_renderer->readLinear();
        };
        const std::vector<float> one = floorOf(1), cut = floorOf(8);
        float worst = 0.0f;
        int differing = 0;
        for (std::size_t i = 0; i < one.size(); i += 4) {
            const float d = std::abs(one[i + 1] - cut[i + 1]);
            worst = std::max(worst, d);
            differing += d > 0.01f;
        }
        qInfo("one quad against 8 x 8: %d of %zu pixels differ by more than 0.01, at most %.4f", differing, one.size() / 4,
              worst);
        // The two triangulations round a pixel's UV apart by an ulp or so, which moves a texel
        // boundary across a pixel centre here and there (1 pixel measured); the edges' dashes
        // were 2164 pixels.
        QVERIFY2(differing <= 5, "the triangles' edges show");
    }

    void textureTransformMovesTheLookup()
    {
        // A 2x1 texture, black | white, as emission across the floor (u = 0 at x = -2, 1 at x = 2).
        Scene s = floorScene();
        addBlackLight(s);
        auto px = std::make_shared<ImagePixels>();
        px->width = 2;
        px->height = 1;
        px->rgba = {0, 0, 0, 255, 255, 255, 255, 255};
        Image img;
        img.pixels = px;
        s.images.push_back(img);
        s.samplers.push_back(Sampler{0x2600, 0x2600, 10497, 10497}); // nearest, repeat
        s.textures.push_back(Texture{"bw", 0, 0});
        s.materials[0].emissiveFactor = glm::vec3(1.0f);
        s.materials[0].emissiveTexture = TextureRef{0, 0};
        std::vector<float> plain = renderTop(s);
        QVERIFY(radianceAt(plain, -1.0f, 0.0f) < 0.01f);
        QVERIFY(std::abs(radianceAt(plain, 1.0f, 0.0f) - 1.0f) < 0.01f);
        // Offset by half a texture: the halves swap.
        TextureTransform t;
        t.offset = glm::vec2(0.5f, 0.0f);
        s.materials[0].emissiveTexture.transform = t;
        std::vector<float> shifted = renderTop(s);
        QVERIFY(std::abs(radianceAt(shifted, -1.0f, 0.0f) - 1.0f) < 0.01f);
        QVERIFY(radianceAt(shifted, 1.0f, 0.0f) < 0.01f);
        // TEXCOORD_1 mirrored in u: the halves swap as well.
        s.materials[0].emissiveTexture.transform.reset();
        s.materials[0].emissiveTexture.texCoord = 1;
        Primitive& floor = s.meshes[0].primitives[0];
        for (const glm::vec2& uv : floor.texcoords0)
            floor.texcoords1.push_back(glm::vec2(1.0f - uv.x, uv.y));
        std::vector<float> mirrored = renderTop(s);
        QVERIFY(std::abs(radianceAt(mirrored, -1.0f, 0.0f) - 1.0f) < 0.01f);
        QVERIFY(radianceAt(mirrored, 1.0f, 0.0f) < 0.01f);
    }

    void emissiveIsAddedUnlit()
    {
        Scene s = floorScene();
        s.materials[0].emissiveFactor = glm::vec3(1.0f, 0.5f, 0.25f);
        s.materials[0].emissiveStrength = 4.0f;
        addBlackLight(s);
        std::vector<float> img = renderTop(s);
        std::size_t c = (std::size_t(kSize / 2) * kSize + kSize / 2) * 4;
        QVERIFY(std::abs(img[c] - 4.0f) < 0.01f);
        QVERIFY(std::abs(img[c + 1] - 2.0f) < 0.01f);
        QVERIFY(std::abs(img[c + 2] - 1.0f) < 0.01f);
    }

    void rayTracedShadowsAgreeWithTheShadowMap()
    {
        // A floating box and a see-through pane under a 45-degree sun: the two shadow methods
        // agree but for the map's filtered edge, and the blended pane casts no shadow in either.
        Scene s = floorScene();
        Primitive box = shapes::box(glm::vec3(0.5f));
        box.material = 0;
        s.meshes.push_back(Mesh{"box", {box}});
        s.nodes[addNode(s, "box", {-0.5f, 1, 0.5f})].mesh = 1;
        Material glass;
        glass.name = "glass";
        glass.baseColorFactor = glm::vec4(0.8f, 0.9f, 1.0f, 0.3f);
        glass.alphaMode = AlphaMode::Blend;
        s.materials.push_back(glass);
        Primitive pane = shapes::box(glm::vec3(0.8f, 0.02f, 0.8f));
        pane.material = 1;
        s.meshes.push_back(Mesh{"pane", {pane}});
        s.nodes[addNode(s, "pane", {0.2f, 0.8f, -1.1f})].mesh = 2;
        s.lights.push_back(Light{"sun", Light::Type::Directional, glm::vec3(1.0f), 3.14159265f});
        glm::vec3 dir = glm::normalize(glm::vec3(1, -1, 0));
        s.nodes[addNode(s, "sun", {0, 5, 0}, glm::quatLookAtRH(dir, glm::vec3(0, 0, 1)))].light = 0;
        const std::vector<float> mapped = renderTop(s);
        m_renderer->settings().rayTracedShadows = true;
        auto restore = qScopeGuard([&] { m_renderer->settings().rayTracedShadows = false; });
        const std::vector<float> traced = renderTop(s);
        const float lit = radianceAt(traced, 1.5f, 1.5f);
        int differ = 0;
        for (std::size_t i = 0; i < traced.size(); i += 4)
            differ += std::abs(traced[i + 1] - mapped[i + 1]) > 0.1f * lit;
        const double fraction = double(differ) / (kSize * kSize);
        qInfo("pixels differing by more than 10%% of the lit floor: %.2f%%", 100.0 * fraction);
        QVERIFY2(fraction < 0.03, qPrintable(QString::number(fraction)));
        QVERIFY(radianceAt(traced, 0.5f, 0.5f) < 0.05f * lit);   // under the box, 1 m towards +x
        QVERIFY(radianceAt(traced, 1.0f, -1.1f) > 0.9f * lit);   // under the pane: no shadow
        QVERIFY(radianceAt(mapped, 1.0f, -1.1f) > 0.9f * lit);
    }

    void shadowMapsAreRedrawnOnlyWhenTheirSceneChanges()
    {
        Scene s = floorScene();
        s.lights.push_back(Light{"sun", Light::Type::Directional, glm::vec3(1.0f), 3.0f});
        s.nodes[addNode(s, "sun", {0, 5, 0}, glm::quatLookAtRH(glm::normalize(glm::vec3(1, -1, 0)), glm::vec3(0, 0, 1)))]
            .light = 0;
        s.lights.push_back(Light{"bulb", Light::Type::Point, glm::vec3(1.0f), 1.0f});
        s.nodes[addNode(s, "bulb", {0, 1, 0})].light = 1;
        renderTop(s);
        QCOMPARE(m_renderer->stats().shadowMapRenders, 2); // the sun's map and the bulb's cube
        RenderCamera moved = topCamera();
        moved.view = glm::translate(moved.view, glm::vec3(0.3f, 0, 0));
        m_renderer->render(moved, kSize, kSize);
        QCOMPARE(m_renderer->stats().shadowMapRenders, 0); // the camera is not what they see
        const std::vector<float> cached = m_renderer->readLinear();
        m_renderer->editScene([](RenderScene& rs) { rs.lights[1].colorIntensity.a *= 2.0f; }, RenderChangeLights);
        m_renderer->render(moved, kSize, kSize);
        QCOMPARE(m_renderer->stats().shadowMapRenders, 2);
        m_renderer->editScene([](RenderScene& rs) { rs.lights[1].colorIntensity.a *= 0.5f; }, RenderChangeLights);
        m_renderer->render(moved, kSize, kSize);
        QVERIFY(m_renderer->readLinear() == cached); // the redrawn maps light it as the cached ones did
    }

    /// The G-buffer's velocity (uv units per frame) of the last frame, RG per pixel.
    std::vector<float> readVelocity()
    {
        const gl::Texture& t = m_renderer->gbuffer().target().color(GbufferPass::VelocityNormal);
        std::vector<float> px(std::size_t(t.width()) * t.height() * 4);
        glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * 4), px.data());
        return px;
    }

    void velocityFollowsCameraAndInstances()
    {
        Scene s = floorScene();
        Primitive box = shapes::box(glm::vec3(0.5f));
        box.material = 0;
        s.meshes.push_back(Mesh{"box", {box}});
        s.nodes[addNode(s, "box", {0, 0.25f, 0})].mesh = 1;
        addBlackLight(s);
        renderTop(s);
        renderTop(s); // the same camera twice: nothing moves
        auto at = [&](const std::vector<float>& v, float x, float z) {
            int ix = int((x + 2.0f) / 4.0f * kSize), iy = kSize - 1 - int((z + 2.0f) / 4.0f * kSize);
            std::size_t i = (std::size_t(iy) * kSize + ix) * 4;
            return glm::vec2(v[i], v[i + 1]);
        };
        QVERIFY(glm::length(at(readVelocity(), 1.5f, 1.5f)) < 1e-5f);
        // The orthographic camera covers 4 m in x: 0.4 m to +x moves the floor 0.1 of the image to -x.
        RenderCamera moved = topCamera();
        moved.view = glm::translate(moved.view, glm::vec3(-0.4f, 0, 0));
        m_renderer->render(moved, kSize, kSize);
        for (glm::vec2 p : {glm::vec2(1.5f, 1.5f), glm::vec2(0.0f, 0.0f)}) {
            const glm::vec2 v = at(readVelocity(), p.x, p.y);
            QVERIFY2(std::abs(v.x + 0.1f) < 1e-3f && std::abs(v.y) < 1e-3f,
                     qPrintable(QStringLiteral("camera motion at (%1, %2): %3, %4").arg(p.x).arg(p.y).arg(v.x).arg(v.y)));
        }
        // The box 0.2 m to +z (down the image) under a still camera: only the box moves.
        m_renderer->render(moved, kSize, kSize);
        m_renderer->editScene(
            [](RenderScene& rs) {
                for (RenderInstance& inst : rs.instances)
                    if (inst.mesh == 1)
                        inst.world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.2f)) * inst.world;
            },
            RenderChangeInstances);
        m_renderer->render(moved, kSize, kSize);
        const std::vector<float> v = readVelocity();
        // The camera sits 0.4 m to +x: world x appears where x - 0.4 would on the unmoved camera.
        const glm::vec2 onBox = at(v, 0.1f - 0.4f, 0.2f), onFloor = at(v, 0.4f, 1.5f);
        QVERIFY2(std::abs(onBox.x) < 1e-3f && std::abs(onBox.y + 0.05f) < 1e-3f,
                 qPrintable(QStringLiteral("box: %1, %2").arg(onBox.x).arg(onBox.y)));
        QVERIFY(glm::length(onFloor) < 1e-5f);
    }

    void frustumCullingChangesNoPixel()
    {
        RenderScene rs = RenderSceneBuilder::build(makeDefaultScene());
        m_renderer->updateScene(rs, RenderChangeAll);
        RenderCamera camera = RenderSceneBuilder::framingCamera(m_renderer->scene());
        camera.view = glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(0, 1, 0)) * camera.view; // part of the room off screen
        m_renderer->settings().frustumCulling = false;
        m_renderer->render(camera, 160, 90);
        const std::vector<float> all = m_renderer->readLinear();
        m_renderer->settings().frustumCulling = true;
        m_renderer->render(camera, 160, 90);
        QVERIFY(m_renderer->readLinear() == all);
    }

    void defaultSceneMatchesReference()
    {
        Scene s = makeDefaultScene();
        RenderScene rs = RenderSceneBuilder::build(s);
        m_renderer->updateScene(rs, RenderChangeAll);
        RenderCamera cam;
        QVERIFY(RenderSceneBuilder::sceneCamera(s, {}, &cam));
        const int w = 320, h = 180;
        m_renderer->render(cam, w, h);
        std::vector<float> linear = m_renderer->readLinear();
        for (float v : linear)
            QVERIFY2(std::isfinite(v), "NaN or Inf in the default scene's radiance");
        std::vector<std::uint8_t> px = m_renderer->readDisplay();

        const QString refPath = QStringLiteral(LUCENT_TEST_DATA_DIR "/default_scene_320x180.png");
        if (qEnvironmentVariableIsSet("LUCENT_UPDATE_REFERENCES")) {
            writeDisplayImage(refPath.toStdString(), w, h, px);
            QSKIP("reference image rewritten");
        }
        int rw = 0, rh = 0;
        std::vector<float> ref;
        try {
            ref = readImageRgba(refPath.toStdString(), &rw, &rh);
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        QCOMPARE(rw, w);
        QCOMPARE(rh, h);
        // Tolerance: mean absolute error under 1.5/255 and at most 0.5% of pixels off by more
        // than 10/255 (rasterization and JIT differences between Mesa versions and GPUs).
        double sum = 0.0;
        int bad = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                float worst = 0.0f;
                for (int c = 0; c < 3; ++c) {
                    float a = px[(std::size_t(h - 1 - y) * w + x) * 4 + c] / 255.0f;
                    float b = ref[(std::size_t(y) * w + x) * 4 + c];
                    sum += std::abs(a - b);
                    worst = std::max(worst, std::abs(a - b));
                }
                bad += worst > 10.0f / 255.0f;
            }
        double mae = sum / (double(w) * h * 3);
        qInfo("mean abs error %.5f (%.2f/255), pixels over 10/255: %d", mae, mae * 255, bad);
        if (mae >= 1.5 / 255.0 || bad > w * h / 200) {
            QTemporaryDir keep;
            keep.setAutoRemove(false);
            writeDisplayImage(keep.filePath("default_scene_actual.png").toStdString(), w, h, px);
            qWarning("actual image kept at %s", qPrintable(keep.filePath("default_scene_actual.png")));
        }
        QVERIFY(mae < 1.5 / 255.0);
        QVERIFY(bad <= w * h / 200);
    }

    void defaultSceneTexturedFloorHasContrast()
    {
        // The checker texture is visible: the floor has light and dark squares.
        Scene s = makeDefaultScene();
        RenderScene rs = RenderSceneBuilder::build(s);
        rs.skyAmbient = rs.groundAmbient = glm::vec3(0.2f);
        m_renderer->updateScene(rs, RenderChangeAll);
        m_renderer->settings().shadows = false;
        m_renderer->render(topCamera(), kSize, kSize);
        m_renderer->settings().shadows = true;
        std::vector<float> img = m_renderer->readLinear();
        float lo = 1e9f, hi = 0.0f;
        for (float x = -1.9f; x < 1.9f; x += 0.1f) {
            float v = radianceAt(img, x, 1.9f);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        QVERIFY2(hi > lo * 1.3f, "no checker contrast on the floor");
    }

    void shaderErrorNamesFileAndLine()
    {
        QTemporaryDir dir;
        std::ofstream(QDir(dir.path()).filePath("ok.vert").toStdString())
            << "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";
        std::ofstream(QDir(dir.path()).filePath("broken.frag").toStdString())
            << "#version 450 core\n#include \"helpers.glsl\"\nout vec4 c;\nvoid main() { c = vec4(helper()); }\n";
        std::ofstream(QDir(dir.path()).filePath("helpers.glsl").toStdString())
            << "// helpers\nfloat helper()\n{ return undefinedThing; }\n";
        try {
            gl::Program::graphics(dir.path().toStdString(), "ok.vert", "broken.frag");
            QFAIL("a broken shader compiled");
        } catch (const gl::ShaderError& e) {
            qInfo("%s", e.what());
            QVERIFY2(std::string(e.what()).find("helpers.glsl:3") != std::string::npos, e.what());
        }
    }

    void headlessRenderWritesExrWithLinearRadiance()
    {
        QTemporaryDir dir;
        Scene s = floorScene();
        s.materials[0].emissiveFactor = glm::vec3(2.0f);
        addBlackLight(s);
        s.cameras.push_back(Camera{"top"});
        NodeId cam = addNode(s, "top", {0, 3, 0}, glm::quatLookAtRH(glm::vec3(0, -1, 0), glm::vec3(0, 0, -1)));
        s.nodes[cam].camera = 0;
        m_renderer.reset();
        m_context.reset(); // the headless path makes its own context
        HeadlessRenderRequest req;
        req.width = 32;
        req.height = 32;
        req.output = dir.filePath("f.exr").toStdString();
        std::string err = renderSceneToFile(s, req);
        QVERIFY2(err.empty(), err.c_str());
        int w = 0, h = 0;
        std::vector<float> img = readImageRgba(req.output, &w, &h);
        QCOMPARE(w, 32);
        // Emission 2 with exposure 1 and no tonemapping: the EXR holds 2.0 plus a little ambient
        // (a tonemapped value could not exceed 1).
        float v = img[(16 * 32 + 16) * 4];
        QVERIFY2(v > 2.0f && v < 2.1f, qPrintable(QString::number(v)));
    }
};

QTEST_GUILESS_MAIN(RendererTest)
#include "RendererTest.moc"
