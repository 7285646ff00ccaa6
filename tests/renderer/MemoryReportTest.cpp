// The memory report against sizes worked out independently: texture storage from what GL says
// each level holds, the voxel grid's bytes at two resolutions, buffers as GL sized them; memory
// that follows the scene (a 2-triangle scene against a 100k-triangle one, an empty scene, a
// small scene after a large one in the same renderer); `lucent info --memory --json`.
#include "MemoryReport.h"
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "document/MeshShapes.h"
#include "document/RenderSceneBuilder.h"
#include "gl/Buffer.h"
#include "gl/Texture.h"
#include "passes/ShadowCubePass.h"
#include "passes/VoxelGridLayout.h"
#include "passes/VoxelizePass.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <memory>

using namespace lucent;

namespace {

/// Bytes of `t`'s storage as GL describes it: per level its width, height and depth (layers for
/// arrays) and the bits of each component of its internal format.
std::size_t queriedBytes(const gl::Texture& t)
{
    GLint levels = 0;
    glGetTextureParameteriv(t.id(), GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    std::size_t bytes = 0;
    for (GLint l = 0; l < levels; ++l) {
        GLint w = 0, h = 0, d = 0, bits = 0;
        glGetTextureLevelParameteriv(t.id(), l, GL_TEXTURE_WIDTH, &w);
        glGetTextureLevelParameteriv(t.id(), l, GL_TEXTURE_HEIGHT, &h);
        glGetTextureLevelParameteriv(t.id(), l, GL_TEXTURE_DEPTH, &d);
        for (GLenum c : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                         GL_TEXTURE_DEPTH_SIZE, GL_TEXTURE_STENCIL_SIZE}) {
            GLint b = 0;
            glGetTextureLevelParameteriv(t.id(), l, c, &b);
            bits += b;
        }
        bytes += std::size_t(w) * std::size_t(h) * std::size_t(d) * std::size_t(bits / 8);
    }
    return bytes;
}

/// Texels of a full 3D mip chain of n, worked out level by level.
std::size_t chainTexels(glm::ivec3 n)
{
    std::size_t texels = 0;
    while (true) {
        texels += std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z);
        if (n.x == 1 && n.y == 1 && n.z == 1)
            return texels;
        n = glm::max(n / 2, glm::ivec3(1));
    }
}

NodeId addMeshNode(Scene& s, Primitive prim, const char* name, glm::vec3 at = glm::vec3(0.0f))
{
    prim.material = 0;
    Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(prim));
    s.meshes.push_back(std::move(mesh));
    Node n;
    n.id = s.nextNodeId++;
    n.name = name;
    n.mesh = int(s.meshes.size()) - 1;
    n.transform.translation = at;
    s.nodes[n.id] = n;
    s.roots.push_back(n.id);
    return n.id;
}

Scene withMaterial()
{
    Scene s;
    Material grey;
    grey.name = "grey";
    s.materials.push_back(grey);
    return s;
}

/// A floor and a box on it: a scene with volume, for the voxel grid.
Scene boxScene()
{
    Scene s = withMaterial();
    addMeshNode(s, shapes::plane({4.0f, 4.0f}), "floor");
    addMeshNode(s, shapes::box({1.0f, 1.0f, 1.0f}), "box", {0.0f, 0.5f, 0.0f});
    return s;
}

Scene quadScene()
{
    Scene s = withMaterial();
    addMeshNode(s, shapes::plane({4.0f, 4.0f}), "floor");
    return s;
}

/// 320 x 160 quads of a sphere: 102400 triangles.
Scene denseScene()
{
    Scene s = withMaterial();
    addMeshNode(s, shapes::sphere(1.0f, 320, 160), "sphere");
    return s;
}

RenderCamera frontCamera()
{
    RenderCamera c;
    c.view = glm::lookAt(glm::vec3(0, 2, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    return c;
}

std::size_t geometryAndBvh(const MemoryReport& r)
{
    const MemoryUse& g = r[MemorySubsystem::Geometry];
    const MemoryUse& b = r[MemorySubsystem::Bvh];
    return g.cpuBytes + g.gpuBytes + b.cpuBytes + b.gpuBytes;
}

} // namespace

class MemoryReportTest : public QObject
{
    Q_OBJECT

    std::unique_ptr<EglContext> m_context;

    /// A renderer with ray-traced shadows (the shadow BVH is built) that has drawn `scene` once.
    std::unique_ptr<Renderer> rendered(const Scene& scene, bool vxgi = false)
    {
        auto r = std::make_unique<Renderer>(findShaderRoot());
        r->settings().vxgi = vxgi;
        r->settings().rayTracedShadows = true;
        r->updateScene(RenderSceneBuilder::build(scene), RenderChangeAll);
        r->render(frontCamera(), 32, 32);
        return r;
    }

private slots:
    void initTestCase()
    {
        try {
            m_context = std::make_unique<EglContext>();
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
    }

    void textureBytesAreWhatGlAllocated()
    {
        // Worked by hand: 8x4 RGBA8 with its chain is 32 + 8 + 2 + 1 texels of 4 bytes.
        QCOMPARE(gl::Texture::storageBytes(GL_TEXTURE_2D, GL_RGBA8, 8, 4, 1, 0), std::size_t(43 * 4));
        // 8x4x2 RGBA16F 3D: 64 + 8 + 2 + 1 texels of 8 bytes (depth halves too).
        QCOMPARE(gl::Texture::storageBytes(GL_TEXTURE_3D, GL_RGBA16F, 8, 4, 2, 0), std::size_t(75 * 8));
        // Two depth cubes of 16: twelve layers that do not shrink.
        QCOMPARE(gl::Texture::storageBytes(GL_TEXTURE_CUBE_MAP_ARRAY, GL_DEPTH_COMPONENT32F, 16, 16, 12, 1),
                 std::size_t(16 * 16 * 12 * 4));
        QVERIFY_THROWS_EXCEPTION(std::logic_error, gl::Texture::texelBytes(GL_COMPRESSED_RGBA));

        gl::Texture a, b, c, d;
        a.create2D(GL_SRGB8_ALPHA8, 100, 37, 0);
        b.create3D(GL_RGBA16F, 24, 8, 16, 0);
        c.createCubeArray(GL_DEPTH_COMPONENT32F, 32, 3);
        d.create3D(GL_R32UI, 16, 16, 8, 1);
        for (const gl::Texture* t : {&a, &b, &c, &d}) {
            QVERIFY(t->bytes() > 0);
            QCOMPARE(t->bytes(), queriedBytes(*t));
        }
        QCOMPARE(gl::Texture().bytes(), std::size_t(0));
    }

    void buffersAllocateWhatTheDataNeeds()
    {
        auto glSize = [](const gl::Buffer& b) {
            GLint64 size = 0;
            glGetNamedBufferParameteri64v(b.id(), GL_BUFFER_SIZE, &size);
            return std::size_t(size);
        };
        std::vector<std::uint8_t> data(3000, 7);
        gl::Buffer b;
        b.upload(data.data(), 1000);
        QCOMPARE(b.capacity(), std::size_t(1000)); // exact: no power-of-two round-up
        QCOMPARE(glSize(b), b.capacity());
        b.upload(data.data(), 1200);
        QCOMPARE(b.capacity(), std::size_t(1500)); // grows by half again
        b.upload(data.data(), 100);
        QCOMPARE(b.capacity(), std::size_t(1500)); // small storage is kept
        std::vector<std::uint8_t> big(1 << 20);
        b.upload(big.data(), big.size());
        QCOMPARE(b.capacity(), big.size());
        b.upload(data.data(), 3000);
        QCOMPARE(b.capacity(), std::size_t(3000)); // a quarter or less of a large one: given back
        QCOMPARE(glSize(b), std::size_t(3000));
        b.upload(data.data(), 1);
        QCOMPARE(b.capacity(), std::size_t(3000));
    }

    void voxelGridBytesMatchItsTextures_data()
    {
        QTest::addColumn<int>("resolution");
        QTest::addColumn<bool>("anisotropic");
        QTest::newRow("64") << 64 << true;
        QTest::newRow("128") << 128 << true;
        QTest::newRow("128 isotropic") << 128 << false;
    }
    void voxelGridBytesMatchItsTextures()
    {
        QFETCH(int, resolution);
        QFETCH(bool, anisotropic);
        Renderer r(findShaderRoot());
        r.settings().vxgi = true;
        r.settings().voxels.resolution = resolution;
        r.settings().voxels.anisotropic = anisotropic;
        r.updateScene(RenderSceneBuilder::build(boxScene()), RenderChangeAll);
        r.render(frontCamera(), 32, 32);
        const VoxelGridLayout& layout = r.voxelLayout();
        QVERIFY(!layout.empty());
        const glm::ivec3 n = layout.size;
        QCOMPARE(std::max({n.x, n.y, n.z}), resolution);
        // Three r32ui channels, the rgba16f grid (its chain when isotropic), six rgba16f
        // half-size chains when anisotropic.
        const std::size_t voxels = std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z);
        const std::size_t expected = voxels * 3 * 4 + (anisotropic ? voxels : chainTexels(n)) * 8 +
                                     (anisotropic ? 6 * chainTexels(n / 2) * 8 : 0);
        const MemoryReport report = r.memoryReport();
        QCOMPARE(report[MemorySubsystem::VoxelGrid].gpuBytes, expected);
        QCOMPARE(layout.gpuBytes(), expected); // the sizing the CLI's table uses for large grids
        // The textures the cones read, as GL reports their levels.
        std::size_t queried = queriedBytes(r.voxels().grid());
        for (int d = 0; d < 6; ++d)
            if (r.voxels().anisotropic(d).id())
                queried += queriedBytes(r.voxels().anisotropic(d));
        QCOMPARE(queried + voxels * 3 * 4, expected);

        // Every subsystem's GPU figure adds up to the total; the G-buffer at 32 x 32 is six
        // RGBA16F attachments and a 32-bit depth.
        std::size_t sum = 0;
        for (const MemoryUse& u : report.rows)
            sum += u.gpuBytes;
        QCOMPARE(report.gpuTotal(), sum);
        QVERIFY(report[MemorySubsystem::RenderTargets].gpuBytes >= std::size_t(32 * 32 * (6 * 8 + 4)));

        // VXGI turned off: the grid is given back.
        r.settings().vxgi = false;
        r.render(frontCamera(), 32, 32);
        QCOMPARE(r.memoryReport()[MemorySubsystem::VoxelGrid].gpuBytes, std::size_t(0));
    }

    void pointShadowsAllocateOneCubePerLight()
    {
        Scene s = quadScene();
        Light lamp;
        lamp.name = "lamp";
        lamp.type = Light::Type::Point;
        lamp.intensity = 10.0f;
        s.lights.push_back(lamp);
        Node n;
        n.id = s.nextNodeId++;
        n.name = "lamp";
        n.light = 0;
        n.transform.translation = {0, 2, 0};
        s.nodes[n.id] = n;
        s.roots.push_back(n.id);
        Renderer r(findShaderRoot());
        r.settings().vxgi = false;
        r.updateScene(RenderSceneBuilder::build(s), RenderChangeAll);
        r.render(frontCamera(), 32, 32);
        QCOMPARE(r.pointShadows().lightCount(), 1);
        const int size = std::max(r.settings().shadowMapSize / 4, 128);
        QCOMPARE(r.pointShadows().cubes().depth(), 6); // one cube, not ShadowCubePass::kMaxLights
        QCOMPARE(r.pointShadows().gpuBytes(), std::size_t(size) * size * 6 * 4);
        QCOMPARE(r.memoryReport()[MemorySubsystem::Shadows].gpuBytes, r.pointShadows().gpuBytes());
    }

    void memoryFollowsTheScene()
    {
        auto small = rendered(quadScene());
        auto dense = rendered(denseScene());
        const std::size_t triangles = dense->scene().triangleCount();
        QVERIFY(triangles >= 100000);
        const std::size_t smallBytes = geometryAndBvh(small->memoryReport());
        const std::size_t denseBytes = geometryAndBvh(dense->memoryReport());
        qInfo("2 triangles: %zu bytes; %zu triangles: %zu bytes (%.1f per triangle)", smallBytes, triangles, denseBytes,
              double(denseBytes) / double(triangles));
        // The quad's share is its few small buffers and vectors: a thousandth of the dense one.
        QVERIFY2(smallBytes * 1000 < denseBytes, qPrintable(QString::number(smallBytes)));
        // Per triangle, CPU and GPU together: a vertex (72 bytes) per two triangles twice over,
        // the indices twice, the BVH's nodes, references and triangle copies on both sides.
        const double perTriangle = double(denseBytes) / double(triangles);
        QVERIFY2(perTriangle > 150.0 && perTriangle < 1000.0, qPrintable(QString::number(perTriangle)));
        // Both sides hold something of each.
        const MemoryReport d = dense->memoryReport();
        QVERIFY(d[MemorySubsystem::Bvh].cpuBytes > triangles * 32);
        QVERIFY(d[MemorySubsystem::Bvh].gpuBytes > triangles * 32);
        QVERIFY(d[MemorySubsystem::Geometry].gpuBytes >= triangles * 12);

        // The same renderer given the quad: its buffers shrink to what the quad needs.
        dense->updateScene(RenderSceneBuilder::build(quadScene()), RenderChangeAll);
        dense->render(frontCamera(), 32, 32);
        const std::size_t after = geometryAndBvh(dense->memoryReport());
        QVERIFY2(after * 100 < denseBytes, qPrintable(QString::number(after)));
    }

    void emptySceneAllocatesAlmostNothing()
    {
        auto empty = rendered(Scene{});
        const MemoryReport r = empty->memoryReport();
        // A few minimum-size buffers (a GL buffer cannot be empty) and vector headroom.
        const std::size_t bytes = geometryAndBvh(r);
        QVERIFY2(bytes <= 8 * 1024, qPrintable(QString::number(bytes)));
        QCOMPARE(r[MemorySubsystem::VoxelGrid].gpuBytes, std::size_t(0));
        QCOMPARE(r[MemorySubsystem::PathTrace].gpuBytes, std::size_t(0));
    }

    void infoMemoryJsonHasTheFields()
    {
        QProcess p;
        p.start(QStringLiteral(LUCENT_BINARY), {"info", "--memory", "--json", "--width", "64", "--height", "48"});
        QVERIFY(p.waitForFinished(600000));
        QCOMPARE(p.exitCode(), 0);
        QJsonParseError error;
        const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput(), &error).object();
        QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
        QCOMPARE(o["width"].toInt(), 64);
        QCOMPARE(o["height"].toInt(), 48);
        QVERIFY(o["triangles"].toDouble() > 0);
        const QJsonArray rows = o["subsystems"].toArray();
        QCOMPARE(rows.size(), MemoryReport::kCount);
        double cpu = 0, gpu = 0;
        QStringList keys;
        for (const QJsonValue& v : rows) {
            const QJsonObject row = v.toObject();
            keys << row["subsystem"].toString();
            QVERIFY(!row["label"].toString().isEmpty());
            cpu += row["cpuBytes"].toDouble();
            gpu += row["gpuBytes"].toDouble();
            const QString key = row["subsystem"].toString();
            if (key == "geometry" || key == "bvh" || key == "voxel_grid" || key == "render_targets")
                QVERIFY2(row["gpuBytes"].toDouble() > 0, qPrintable(row["subsystem"].toString()));
        }
        QCOMPARE(keys, QStringList({"geometry", "bvh", "textures", "voxel_grid", "render_targets", "shadows", "path_trace",
                                    "other"}));
        QCOMPARE(o["total"]["cpuBytes"].toDouble(), cpu);
        QCOMPARE(o["total"]["gpuBytes"].toDouble(), gpu);
        QVERIFY(o["bytesPerTriangle"]["total"].toDouble() > 0);
        const QJsonArray grid = o["voxelGrid"].toArray();
        QCOMPARE(grid.size(), 4);
        int i = 0;
        for (int resolution : {64, 128, 256, 384}) {
            const QJsonObject row = grid[i++].toObject();
            QCOMPARE(row["resolution"].toInt(), resolution);
            QCOMPARE(row["size"].toArray().size(), 3);
            QVERIFY(row["computedBytes"].toDouble() > 0);
            if (resolution <= 128) {
                QCOMPARE(row["source"].toString(), QStringLiteral("measured"));
                QCOMPARE(row["measuredBytes"].toDouble(), row["computedBytes"].toDouble());
            } else {
                QCOMPARE(row["source"].toString(), QStringLiteral("computed"));
                QVERIFY(row["measuredBytes"].isNull());
            }
        }
        // Each doubling of the grid costs several times as much (a cubic grid: ~8x).
        QVERIFY(grid[3].toObject()["computedBytes"].toDouble() > 4 * grid[1].toObject()["computedBytes"].toDouble());
    }
};

QTEST_GUILESS_MAIN(MemoryReportTest)
#include "MemoryReportTest.moc"
