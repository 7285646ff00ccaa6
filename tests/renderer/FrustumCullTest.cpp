// GPU frustum culling (CullPass) on a headless EGL context (Mesa llvmpipe in CI): which records
// the compute pass leaves visible against an independent reference in double precision (boxes
// behind, beside and beyond the frustum, one around the camera, one across the camera plane,
// boxes straddling side planes, mirrored instances), images drawn through the culled indirect
// commands against the direct draws, layered instancing, and when the draw table is rebuilt.
#include "CullRecord.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "gl/Framebuffer.h"
#include "io/GltfImporter.h"
#include "passes/CullPass.h"
#include "passes/DrawList.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

using namespace lucent;

namespace {

constexpr int kSize = 96;
constexpr float kYfov = 0.8f;

glm::mat4 place(glm::vec3 at, glm::vec3 scale) { return glm::scale(glm::translate(glm::mat4(1.0f), at), scale); }

/// A unit cube around the origin (24 vertices, counter-clockwise outside) as one primitive.
void addCubeGeometry(RenderScene& s, int material)
{
    const std::uint32_t firstVertex = std::uint32_t(s.vertices.size());
    const std::uint32_t firstIndex = std::uint32_t(s.indices.size());
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f), u(0.0f), v(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            v = glm::cross(n, u); // cross(u, v) == n: the corners below run counter-clockwise
            const std::uint32_t base = std::uint32_t(s.vertices.size()) - firstVertex;
            for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
                s.vertices.push_back({0.5f * (n + c.x * u + c.y * v), n, c, glm::vec4(0.0f), c, glm::vec4(1.0f)});
            s.indices.insert(s.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    RenderPrimitive p;
    p.firstIndex = firstIndex;
    p.indexCount = std::uint32_t(s.indices.size()) - firstIndex;
    p.baseVertex = std::int32_t(firstVertex);
    p.material = material;
    p.boundsMin = glm::vec3(-0.5f);
    p.boundsMax = glm::vec3(0.5f);
    s.primitives.push_back(p);
    s.meshes.push_back({std::uint32_t(s.primitives.size() - 1), 1});
}

/// A unit quad facing +z as three primitives: two triangles and an empty index range (which
/// makes no record).
void addSplitQuadGeometry(RenderScene& s)
{
    const std::int32_t firstVertex = std::int32_t(s.vertices.size());
    for (glm::vec2 c : {glm::vec2(-0.5f, -0.5f), glm::vec2(0.5f, -0.5f), glm::vec2(0.5f, 0.5f), glm::vec2(-0.5f, 0.5f)})
        s.vertices.push_back({glm::vec3(c, 0.0f), glm::vec3(0, 0, 1), c, glm::vec4(0.0f), c, glm::vec4(1.0f)});
    const std::uint32_t firstPrimitive = std::uint32_t(s.primitives.size());
    const std::uint32_t triangles[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (const auto& t : triangles) {
        RenderPrimitive p;
        p.firstIndex = std::uint32_t(s.indices.size());
        p.indexCount = 3;
        p.baseVertex = firstVertex;
        p.material = 0;
        p.boundsMin = glm::vec3(-0.5f, -0.5f, 0.0f);
        p.boundsMax = glm::vec3(0.5f, 0.5f, 0.0f);
        s.indices.insert(s.indices.end(), std::begin(t), std::end(t));
        s.primitives.push_back(p);
    }
    RenderPrimitive empty;
    empty.firstIndex = std::uint32_t(s.indices.size());
    s.primitives.push_back(empty);
    s.meshes.push_back({firstPrimitive, 3});
}

/// The cube again with its box unset (min > max): never culled, wherever it is.
void addUnboundedCubeGeometry(RenderScene& s)
{
    addCubeGeometry(s, 0);
    s.primitives.back().boundsMin = glm::vec3(1.0f);
    s.primitives.back().boundsMax = glm::vec3(-1.0f);
}

shared::GpuMaterial material(int alphaMode)
{
    shared::GpuMaterial m{};
    m.alphaMode = alphaMode;
    return m;
}

struct TestScene
{
    RenderScene scene;
    std::vector<int> expectVisible; ///< by instance: 1 visible, 0 culled, -1 not stated
};

enum Mesh : std::uint32_t { Cube, BlendedCube, SplitQuad, UnboundedCube };

/// The camera sits at the origin looking down -z (yfov 0.8, square, near 0.1, far 50).
TestScene cullScene()
{
    TestScene t;
    RenderScene& s = t.scene;
    s.materials = {material(0), material(ALPHA_BLEND)};
    addCubeGeometry(s, 0);
    addCubeGeometry(s, 1);
    addSplitQuadGeometry(s);
    addUnboundedCubeGeometry(s);
    auto add = [&](Mesh mesh, const glm::mat4& world, int expected) {
        s.instances.push_back({world, mesh, s.instances.size() + 1});
        t.expectVisible.push_back(expected);
    };
    // A 7 x 7 grid of half-unit boxes in front (the view is 8.5 wide there), the same behind.
    for (float z : {-10.0f, 10.0f})
        for (int i = -3; i <= 3; ++i)
            for (int j = -3; j <= 3; ++j)
                add(Cube, place({2.0f * i, 2.0f * j, z}, glm::vec3(0.5f)), z > 0.0f ? 0 : -1);
    const float side = std::tan(0.5f * kYfov) * 10.0f; // the side planes' offset at z = -10
    add(Cube, place({side, 0.0f, -10.0f}, glm::vec3(0.5f)), 1);   // straddles the right plane
    add(Cube, place({0.0f, -side, -10.0f}, glm::vec3(0.5f)), 1);  // straddles the bottom plane
    add(Cube, place({-side - 0.5f, 0.0f, -10.0f}, glm::vec3(0.5f)), 0); // just outside the left one
    add(Cube, place({30.0f, 0.0f, -5.0f}, glm::vec3(1.0f)), 0);   // far to the side
    add(Cube, place({0.0f, 0.0f, -80.0f}, glm::vec3(1.0f)), 0);   // beyond the far plane
    add(Cube, place({0.0f, 0.0f, 0.0f}, glm::vec3(40.0f)), 1);    // around the camera
    add(Cube, place({0.0f, 0.0f, -0.1f}, glm::vec3(0.3f)), 1);    // across the near and camera planes
    // Across the camera plane but entirely beside the frustum: culled by the right plane.
    add(Cube, place({30.0f, 0.0f, 0.0f}, glm::vec3(10.0f, 10.0f, 40.0f)), 0);
    // Behind the camera, far wider than the view: projecting its corners would flip them.
    add(Cube, place({0.0f, 0.0f, 5.0f}, glm::vec3(20.0f, 20.0f, 2.0f)), 0);
    add(Cube, place({-2.0f, 2.0f, -8.0f}, glm::vec3(-1.0f, 1.0f, 1.0f)), 1); // mirrored, in view
    add(Cube, place({0.0f, 0.0f, 8.0f}, glm::vec3(-1.0f, 1.0f, 1.0f)), 0);   // mirrored, behind
    add(BlendedCube, place({-1.0f, -1.0f, -6.0f}, glm::vec3(1.0f)), 1);
    add(BlendedCube, place({1.5f, 1.0f, -7.0f}, glm::vec3(1.0f)), 1);
    add(BlendedCube, place({0.0f, 0.0f, 12.0f}, glm::vec3(1.0f)), 0);
    add(SplitQuad, place({1.0f, -1.0f, -5.0f}, glm::vec3(2.0f)), 1);
    add(SplitQuad, place({0.0f, 0.0f, 20.0f}, glm::vec3(2.0f)), 0);
    add(UnboundedCube, place({0.0f, 0.0f, 15.0f}, glm::vec3(1.0f)), 1); // behind, but its box is unknown
    s.instances.push_back({glm::mat4(1.0f), 99, 0}); // a mesh that does not exist: no record
    t.expectVisible.push_back(-1);
    return t;
}

glm::mat4 cameraViewProj(const glm::mat4& view, float zfar)
{
    const glm::mat4 proj = zfar > 0.0f ? glm::perspective(kYfov, 1.0f, 0.1f, zfar) : glm::infinitePerspective(kYfov, 1.0f, 0.1f);
    return proj * view;
}

/// The reference: per record in table order (written out here, not CullPass::forEachRecord),
/// whether any clip plane has all eight box corners outside it, in double precision.
struct Reference
{
    std::vector<int> visible; // by record
    std::vector<int> instanceOf;
    int visibleCount = 0;
};

Reference reference(const RenderScene& s, const glm::mat4& viewProj)
{
    Reference r;
    for (std::size_t i = 0; i < s.instances.size(); ++i) {
        const RenderInstance& inst = s.instances[i];
        if (inst.mesh >= s.meshes.size())
            continue;
        const RenderMesh& mesh = s.meshes[inst.mesh];
        const glm::dmat4 m = glm::dmat4(viewProj) * glm::dmat4(inst.world);
        for (std::uint32_t p = mesh.firstPrimitive; p < mesh.firstPrimitive + mesh.primitiveCount; ++p) {
            const RenderPrimitive& prim = s.primitives[p];
            if (prim.indexCount == 0)
                continue;
            bool visible = true;
            if (glm::all(glm::lessThanEqual(prim.boundsMin, prim.boundsMax))) {
                bool outside[6] = {true, true, true, true, true, true};
                for (int k = 0; k < 8; ++k) {
                    const glm::dvec3 corner((k & 1) ? prim.boundsMax.x : prim.boundsMin.x,
                                            (k & 2) ? prim.boundsMax.y : prim.boundsMin.y,
                                            (k & 4) ? prim.boundsMax.z : prim.boundsMin.z);
                    const glm::dvec4 c = m * glm::dvec4(corner, 1.0);
                    for (int a = 0; a < 3; ++a) {
                        outside[2 * a] = outside[2 * a] && c[a] > c.w;
                        outside[2 * a + 1] = outside[2 * a + 1] && c[a] < -c.w;
                    }
                }
                for (bool o : outside)
                    visible = visible && !o;
            }
            r.visible.push_back(visible ? 1 : 0);
            r.instanceOf.push_back(int(i));
            r.visibleCount += visible ? 1 : 0;
        }
    }
    return r;
}

/// The commands in record order (the buffer holds them in batch order: CullPass::slot).
std::vector<shared::GpuDrawCommand> readCommands(const CullPass& cull)
{
    std::vector<shared::GpuDrawCommand> bySlot(std::size_t(cull.recordCount()));
    glGetNamedBufferSubData(cull.commands(), 0, GLsizeiptr(bySlot.size() * sizeof(shared::GpuDrawCommand)), bySlot.data());
    std::vector<shared::GpuDrawCommand> c(bySlot.size());
    for (std::size_t r = 0; r < c.size(); ++r)
        c[r] = bySlot[cull.slot(std::uint32_t(r))];
    return c;
}

} // namespace

class FrustumCullTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<CullPass> m_cull;
    std::unique_ptr<gl::Program> m_program;
    gl::Framebuffer m_fb;

    /// Every record's command against the reference for `viewProj`; returns the visible count.
    int checkAgainstReference(const GpuScene& gpu, const glm::mat4& viewProj, int instances)
    {
        m_cull->cull(gpu, viewProj, instances);
        const Reference ref = reference(gpu.scene(), viewProj);
        const std::vector<shared::GpuDrawCommand> commands = readCommands(*m_cull);
        if (commands.size() != ref.visible.size()) {
            qWarning("%d records, the reference has %d", m_cull->recordCount(), int(ref.visible.size()));
            return -1;
        }
        for (std::size_t r = 0; r < commands.size(); ++r)
            if (commands[r].instanceCount != std::uint32_t(ref.visible[r] ? instances : 0)) {
                qWarning("record %d (instance %d): instanceCount %u, the reference says %s", int(r), ref.instanceOf[r],
                         commands[r].instanceCount, ref.visible[r] ? "visible" : "culled");
                return -1;
            }
        if (m_cull->visibleCount() != ref.visibleCount) {
            qWarning("counter %d, reference %d", m_cull->visibleCount(), ref.visibleCount);
            return -1;
        }
        return ref.visibleCount;
    }

    /// Additive coverage: each fragment adds 1/16 with no depth test, so the image counts the
    /// draws (and instances) over each pixel whatever order they come in. Opaque draws in table
    /// order, then blended ones back to front, as the forward pass draws them.
    std::vector<float> render(const GpuScene& gpu, const glm::mat4& viewProj, const CullPass* cull, int instances)
    {
        m_fb.bind();
        glViewport(0, 0, kSize, kSize);
        const float zero[4] = {0, 0, 0, 0};
        glClearNamedFramebufferfv(m_fb.id(), GL_COLOR, 0, zero);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
        m_program->use();
        m_program->set("uViewProj", viewProj);
        m_program->set("uColor", glm::vec4(1.0f / 16.0f));
        DrawFilter f;
        f.bindTextures = false;
        f.instances = instances;
        f.cull = cull;
        f.blended = false;
        drawScene(gpu, *m_program, f);
        f.blended = true;
        f.opaque = false;
        const glm::vec3 eye = glm::vec3(glm::inverse(viewProj) * glm::vec4(0, 0, -1, 1));
        drawScene(gpu, *m_program, f, nullptr, &eye);
        glDisable(GL_BLEND);
        std::vector<float> px(std::size_t(kSize) * kSize * 4);
        glGetTextureImage(m_fb.color(0).id(), 0, GL_RGBA, GL_FLOAT, GLsizei(px.size() * sizeof(float)), px.data());
        return px;
    }

private slots:
    void initTestCase()
    {
        try {
            m_context = std::make_unique<EglContext>();
            m_cull = std::make_unique<CullPass>(findShaderRoot());
            m_program = std::make_unique<gl::Program>(gl::Program::graphics(findShaderRoot(), "mesh.vert", "highlight.frag"));
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        m_fb.create(kSize, kSize, {GL_RGBA32F}, 0);
    }
    void cleanupTestCase()
    {
        m_program.reset();
        m_cull.reset();
        m_fb = gl::Framebuffer();
        m_context.reset();
    }

    void referenceAgreesWithTheSceneAsBuilt()
    {
        // The reference itself, on the boxes whose answer is known by construction.
        const TestScene t = cullScene();
        const Reference ref = reference(t.scene, cameraViewProj(glm::mat4(1.0f), 50.0f));
        for (std::size_t r = 0; r < ref.visible.size(); ++r) {
            const int expected = t.expectVisible[std::size_t(ref.instanceOf[r])];
            if (expected >= 0)
                QVERIFY2(ref.visible[r] == expected, qPrintable(QString("instance %1").arg(ref.instanceOf[r])));
        }
        // 49 + 49 grid cubes, 15 single boxes and 2 x 2 quad triangles; the empty range and the
        // missing mesh make none.
        QCOMPARE(int(ref.visible.size()), 49 + 49 + 15 + 4);
    }

    void visibleRecordsMatchTheReference()
    {
        const TestScene t = cullScene();
        GpuScene gpu;
        gpu.update(t.scene, RenderChangeAll);
        int records = 0;
        CullPass::forEachRecord(gpu.scene(), [&](std::uint32_t r, const RenderInstance&, const RenderPrimitive&) {
            QCOMPARE(int(r), records);
            ++records;
        });
        QCOMPARE(records, 49 + 49 + 15 + 4);
        // Straight ahead with a far plane, with an infinite one, then turned and moved: each
        // culls some records and keeps others.
        const glm::mat4 turned = glm::lookAt(glm::vec3(3, 1, 2), glm::vec3(-4, 0, -9), glm::vec3(0, 1, 0));
        const struct { glm::mat4 viewProj; const char* what; } views[] = {
            {cameraViewProj(glm::mat4(1.0f), 50.0f), "ahead"},
            {cameraViewProj(glm::mat4(1.0f), 0.0f), "infinite far plane"},
            {cameraViewProj(turned, 50.0f), "turned"},
            {glm::ortho(-5.0f, 5.0f, -5.0f, 5.0f, 0.1f, 30.0f), "orthographic"},
        };
        for (const auto& v : views) {
            const int visible = checkAgainstReference(gpu, v.viewProj, 1);
            QVERIFY2(visible > 0 && visible < records, v.what);
            QCOMPARE(m_cull->recordCount(), records);
        }
        // Only the far plane hides the box at z = -80.
        QCOMPARE(checkAgainstReference(gpu, views[1].viewProj, 1), checkAgainstReference(gpu, views[0].viewProj, 1) + 1);
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR));
    }

    void culledImageEqualsTheDirectOne()
    {
        const TestScene t = cullScene();
        GpuScene gpu;
        gpu.update(t.scene, RenderChangeAll);
        const glm::mat4 views[] = {cameraViewProj(glm::mat4(1.0f), 50.0f),
                                   cameraViewProj(glm::lookAt(glm::vec3(3, 1, 2), glm::vec3(-4, 0, -9), glm::vec3(0, 1, 0)), 50.0f)};
        for (const glm::mat4& viewProj : views) {
            const std::vector<float> direct = render(gpu, viewProj, nullptr, 1);
            m_cull->cull(gpu, viewProj);
            QVERIFY(m_cull->visibleCount() < m_cull->recordCount());
            const std::vector<float> culled = render(gpu, viewProj, m_cull.get(), 1);
            double sum = 0.0;
            for (float v : direct)
                sum += v;
            QVERIFY(sum > 0.0);
            QVERIFY(culled == direct);
        }
        QCOMPARE(glGetError(), GLenum(GL_NO_ERROR));
    }

    void mirroredInstancesKeepTheirFaces()
    {
        // Back-face culling on. A quad mirrored in x still faces the camera and must be drawn;
        // one mirrored in z faces away and must not be, through the indirect path as directly.
        TestScene t = cullScene();
        RenderScene& s = t.scene;
        s.instances.clear();
        s.instances.push_back({place({-1.5f, 0.0f, -4.0f}, glm::vec3(-1.0f, 1.0f, 1.0f)), Cube, 1});
        s.instances.push_back({place({1.5f, 0.0f, -4.0f}, glm::vec3(1.0f, -1.0f, -1.2f)), Cube, 2});
        s.instances.push_back({place({0.0f, 1.2f, -4.0f}, glm::vec3(-1.0f, 1.0f, 1.0f)), SplitQuad, 3});
        s.instances.push_back({place({0.0f, -1.2f, -4.0f}, glm::vec3(1.0f, 1.0f, -1.0f)), SplitQuad, 4});
        s.instances.push_back({place({0.0f, 0.0f, 6.0f}, glm::vec3(-1.0f)), Cube, 5});
        GpuScene gpu;
        gpu.update(s, RenderChangeAll);
        const glm::mat4 viewProj = cameraViewProj(glm::mat4(1.0f), 50.0f);
        QCOMPARE(checkAgainstReference(gpu, viewProj, 1), 6); // all but the cube behind
        const std::vector<float> direct = render(gpu, viewProj, nullptr, 1);
        const std::vector<float> culled = render(gpu, viewProj, m_cull.get(), 1);
        QVERIFY(culled == direct);
        auto at = [&](glm::vec3 world) {
            const glm::vec4 c = viewProj * glm::vec4(world, 1.0f);
            const int x = int((c.x / c.w * 0.5f + 0.5f) * kSize), y = int((c.y / c.w * 0.5f + 0.5f) * kSize);
            return culled[(std::size_t(y) * kSize + x) * 4]; // rows bottom-up, as GL reads them
        };
        QCOMPARE(at({0.0f, 1.2f, -4.0f}), 1.0f / 16.0f);
        QCOMPARE(at({0.0f, -1.2f, -4.0f}), 0.0f);
        // A closed cube's front faces cover each pixel of it once, mirrored or not.
        QCOMPARE(at({-1.5f, 0.0f, -4.0f}), 1.0f / 16.0f);
        QCOMPARE(at({1.5f, 0.0f, -4.0f}), 1.0f / 16.0f);
        for (float v : culled)
            QVERIFY(v == 0.0f || v == 1.0f / 16.0f);
    }

    void layeredInstancesAreDrawnEachTime()
    {
        const TestScene t = cullScene();
        GpuScene gpu;
        gpu.update(t.scene, RenderChangeAll);
        const glm::mat4 viewProj = cameraViewProj(glm::mat4(1.0f), 50.0f);
        QVERIFY(checkAgainstReference(gpu, viewProj, 6) > 0); // visible commands carry instanceCount 6
        QVERIFY(m_cull->current(gpu, 6));
        QVERIFY(!m_cull->current(gpu, 1));
        const std::vector<float> once = render(gpu, viewProj, nullptr, 1);
        const std::vector<float> direct = render(gpu, viewProj, nullptr, 6);
        const std::vector<float> culled = render(gpu, viewProj, m_cull.get(), 6);
        QVERIFY(culled == direct);
        for (std::size_t i = 0; i < once.size(); ++i)
            QCOMPARE(direct[i], 6.0f * once[i]);
    }

    void tableFollowsSceneChanges()
    {
        const TestScene t = cullScene();
        GpuScene gpu;
        gpu.update(t.scene, RenderChangeAll);
        CullPass cull(findShaderRoot());
        const glm::mat4 viewProj = cameraViewProj(glm::mat4(1.0f), 50.0f);
        cull.cull(gpu, viewProj);
        const int before = cull.visibleCount();
        cull.cull(gpu, viewProj);
        QCOMPARE(cull.rebuilds(), 1); // nothing changed: the table stays
        gpu.edit([](RenderScene&) {}, RenderChangeMaterials);
        cull.cull(gpu, viewProj);
        QCOMPARE(cull.rebuilds(), 1);
        QVERIFY(cull.current(gpu, 1));
        // Moving a culled grid box into view: stale until culled again, then one more visible.
        gpu.edit([](RenderScene& s) { s.instances[49].world = place({0.0f, 0.0f, -12.0f}, glm::vec3(0.5f)); },
                 RenderChangeInstances);
        QVERIFY(!cull.current(gpu, 1));
        cull.cull(gpu, viewProj);
        QCOMPARE(cull.rebuilds(), 2);
        QCOMPARE(cull.visibleCount(), before + 1);
        // Another scene with the same content still gets its own table.
        GpuScene other;
        other.update(gpu.scene(), RenderChangeAll);
        QVERIFY(!cull.current(other, 1));
        cull.cull(other, viewProj);
        QCOMPARE(cull.rebuilds(), 3);
        // An empty scene: no records, nothing visible.
        GpuScene empty;
        empty.update(RenderScene{}, RenderChangeAll);
        cull.cull(empty, viewProj);
        QCOMPARE(cull.recordCount(), 0);
        QCOMPARE(cull.visibleCount(), 0);
    }

    void culledShareOfRealScenes()
    {
        // Records left visible from a few viewpoints inside shared scenes, against the reference
        // (the share culled is printed: what culling saves the rasterizer on real scenes).
        int scenes = 0;
        for (const char* name : {"sponza-dabrovic/sponza.gltf", "littlest-tokyo/LittlestTokyo.glb"}) {
            const std::filesystem::path file = std::filesystem::path(LUCENT_SCENES_DIR) / name;
            if (!std::filesystem::exists(file))
                continue;
            ImportResult imported = GltfImporter::load(file.string(), ImageDecoding::Deferred);
            QVERIFY2(imported.ok, name);
            ++scenes;
            GpuScene gpu;
            gpu.update(RenderSceneBuilder::build(imported.scene), RenderChangeAll);
            glm::vec3 lo, hi;
            gpu.scene().worldBounds(lo, hi);
            const glm::vec3 size = hi - lo, eye = 0.5f * (lo + hi) - glm::vec3(0.0f, 0.3f * size.y, 0.0f);
            for (const glm::vec3 dir : {glm::vec3(1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(-1, 0.4f, 0.3f), glm::vec3(0, 1, 0)}) {
                const glm::vec3 up = std::abs(glm::normalize(dir).y) > 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
                const glm::mat4 viewProj = glm::perspective(0.9f, 16.0f / 9.0f, 0.01f * glm::length(size), 2.0f * glm::length(size)) *
                                           glm::lookAt(eye, eye + dir, up);
                const int visible = checkAgainstReference(gpu, viewProj, 1);
                QVERIFY(visible > 0);
                const auto t0 = std::chrono::steady_clock::now();
                m_cull->cull(gpu, viewProj);
                glFinish();
                const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                double triangles = 0.0, kept = 0.0;
                for (const shared::GpuDrawCommand& c : readCommands(*m_cull)) {
                    triangles += c.count / 3;
                    kept += c.instanceCount ? c.count / 3 : 0;
                }
                qInfo("%s looking (%.1f, %.1f, %.1f): %d of %d records visible (%.0f%% culled), %.0f%% of the triangles "
                      "culled; cull %.3f ms",
                      name, dir.x, dir.y, dir.z, visible, m_cull->recordCount(),
                      100.0 * (1.0 - double(visible) / m_cull->recordCount()), 100.0 * (1.0 - kept / triangles), ms);
            }
        }
        if (scenes == 0)
            QSKIP("the shared scenes are not there");
    }
};

QTEST_GUILESS_MAIN(FrustumCullTest)
#include "FrustumCullTest.moc"
