// VXGI on a headless EGL context (Mesa llvmpipe in CI): the grid's layout, voxelization of
// planes from every orientation (exact voxels, no holes), the mip chain's averages, cone
// tracing inside a uniformly emitting enclosure against the analytic answer, and the Cornell box
// against the path tracer: VXGI's error and the raster path's, both recorded.
#include "PathTracerTestScenes.h"

#include "Renderer.h"
#include "passes/ConeTracePass.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"
#include "passes/VoxelGridLayout.h"
#include "passes/VoxelizePass.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>

using namespace lucent;

namespace {

RenderCamera lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov)
{
    RenderCamera c;
    c.view = glm::lookAt(eye, target, up);
    c.yfov = yfov;
    c.znear = 0.01f;
    c.zfar = 100.0f;
    return c;
}

/// Level `level` of the voxel grid, RGBA float, x fastest.
std::vector<float> readGrid(const gl::Texture& grid, int level, glm::ivec3* size)
{
    *size = glm::max(glm::ivec3(grid.width(), grid.height(), grid.depth()) >> level, glm::ivec3(1));
    std::vector<float> v(std::size_t(size->x) * size->y * size->z * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(grid.id(), level, GL_RGBA, GL_FLOAT, GLsizei(v.size() * sizeof(float)), v.data());
    return v;
}

std::size_t at(glm::ivec3 v, glm::ivec3 n) { return ((std::size_t(v.z) * n.y + v.y) * n.x + v.x) * 4; }

/// A square quad of half-width `half` through `centre` with unit normal `n` (both faces drawn:
/// voxelization culls nothing).
void addSquare(RenderScene& s, glm::vec3 centre, glm::vec3 n, float half, int material)
{
    glm::vec3 u = glm::normalize(glm::cross(n, std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    glm::vec3 v = glm::cross(n, u);
    pttest::addQuad(s, centre - half * u - half * v, centre + half * u - half * v, centre + half * u + half * v,
                    centre - half * u + half * v, material);
}

double relMse(const std::vector<float>& image, const std::vector<float>& reference)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < image.size(); ++i) {
        const double d = double(image[i]) - reference[i];
        sum += d * d / (double(reference[i]) * reference[i] + 0.01);
    }
    return sum / double(image.size());
}

} // namespace

class VxgiTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;
    std::unique_ptr<Renderer> m_renderer;

    /// Voxelizes `scene` into the grid [-1, 1]^3 at `resolution` (a frame is rendered to do it).
    void voxelize(RenderScene scene, int resolution, bool anisotropic = true)
    {
        m_renderer->updateScene(std::move(scene), RenderChangeAll);
        RenderSettings& s = m_renderer->settings();
        s.vxgi = true;
        s.voxels.resolution = resolution;
        s.voxels.automaticBounds = false;
        s.voxels.min = glm::vec3(-1.0f);
        s.voxels.max = glm::vec3(1.0f);
        s.voxels.anisotropic = anisotropic;
        m_renderer->render(lookAt({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 0.8f), 8, 8);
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
    }
    void cleanupTestCase()
    {
        m_renderer.reset();
        m_context.reset();
    }

    void layoutFollowsTheScene()
    {
        VoxelGridSettings s; // automatic bounds, 128
        // A flat scene gets a flat grid of cubic voxels with a voxel of margin all round.
        VoxelGridLayout g = VoxelGridLayout::compute(s, glm::vec3(-5, 0, -2.5f), glm::vec3(5, 1, 2.5f));
        QCOMPARE(g.size, glm::ivec3(128, 16, 72));
        QCOMPARE(g.voxelSize, 10.0f / 126.0f);
        const glm::vec3 lo(-5, 0, -2.5f), hi(5, 1, 2.5f);
        for (int a = 0; a < 3; ++a) {
            QVERIFY(g.size[a] % 8 == 0);
            QVERIFY(g.min[a] <= lo[a] - g.voxelSize * 0.99f);
            QVERIFY(g.max[a] >= hi[a] + g.voxelSize * 0.99f);
            QCOMPARE(g.max[a] - g.min[a], float(g.size[a]) * g.voxelSize);
        }
        // Memory follows the voxel count: 128 x 16 x 72 is 1/14 of a 128^3 cube.
        QCOMPARE(g.voxelCount(), std::size_t(128 * 16 * 72));
        // Explicit bounds are used as given; resolution is clamped to 64..512.
        s.automaticBounds = false;
        s.min = glm::vec3(-1.0f);
        s.max = glm::vec3(1.0f);
        s.resolution = 2000;
        g = VoxelGridLayout::compute(s, glm::vec3(-5.0f), glm::vec3(5.0f));
        QCOMPARE(g.size, glm::ivec3(512));
        QCOMPARE(g.min, glm::vec3(-1.0f));
        QCOMPARE(g.max, glm::vec3(1.0f));
        // An empty, flat-to-a-point or non-finite box gives no grid rather than a huge one.
        s.automaticBounds = true;
        QVERIFY(VoxelGridLayout::compute(s, glm::vec3(1.0f), glm::vec3(-1.0f)).empty());
        QVERIFY(VoxelGridLayout::compute(s, glm::vec3(2.0f), glm::vec3(2.0f)).empty());
        QVERIFY(VoxelGridLayout::compute(s, glm::vec3(NAN), glm::vec3(1.0f)).empty());
        QVERIFY(VoxelGridLayout::compute(s, glm::vec3(-INFINITY), glm::vec3(1.0f)).empty());
    }

    void followCameraGridMovesInWholeVoxels()
    {
        VoxelGridSettings s;
        s.followCamera = true;
        s.min = glm::vec3(-4.0f);
        s.max = glm::vec3(4.0f); // an 8-unit box: 128 voxels of 1/16
        const glm::vec3 lo(-100.0f), hi(100.0f);
        const VoxelGridLayout a = VoxelGridLayout::compute(s, lo, hi, glm::vec3(10.01f, 0.0f, -3.0f));
        QCOMPARE(a.size, glm::ivec3(128));
        QCOMPARE(a.voxelSize, 1.0f / 16.0f);
        QCOMPARE(0.5f * (a.min + a.max), glm::vec3(10.0f, 0.0f, -3.0f)); // snapped to a voxel
        // A move within half a voxel keeps the grid (no re-voxelization); a larger one moves it
        // by whole voxels, so voxels keep their places in the world.
        QVERIFY(VoxelGridLayout::compute(s, lo, hi, glm::vec3(10.03f, 0.0f, -3.0f)) == a);
        const VoxelGridLayout b = VoxelGridLayout::compute(s, lo, hi, glm::vec3(10.2f, 0.0f, -3.0f));
        const glm::vec3 moved = (b.min - a.min) / a.voxelSize;
        QCOMPARE(glm::round(moved), moved);
        QCOMPARE(moved.x, 3.0f);
        // Off, the camera does not matter.
        s.followCamera = false;
        QVERIFY(VoxelGridLayout::compute(s, lo, hi, glm::vec3(50.0f)) == VoxelGridLayout::compute(s, lo, hi));
    }

    void axisPlaneVoxelizesToOneLayer_data()
    {
        QTest::addColumn<int>("axis");
        QTest::newRow("x") << 0;
        QTest::newRow("y") << 1;
        QTest::newRow("z") << 2;
    }
    void axisPlaneVoxelizesToOneLayer()
    {
        QFETCH(int, axis);
        const int res = 64, layer = 20;
        const float voxel = 2.0f / res;
        RenderScene scene = pttest::emptyScene();
        scene.materials.push_back(pttest::plainMaterial(glm::vec3(0.5f), 0.0f, 1.0f));
        glm::vec3 n(0.0f), centre(0.0f);
        n[axis] = 1.0f;
        centre[axis] = -1.0f + (layer + 0.5f) * voxel;
        addSquare(scene, centre, n, 1.2f, 0); // wider than the grid: every column is crossed
        voxelize(std::move(scene), res);
        glm::ivec3 size;
        std::vector<float> g = readGrid(m_renderer->voxels().grid(), 0, &size);
        QCOMPARE(size, glm::ivec3(res));
        int wrong = 0, inLayer = 0;
        for (int z = 0; z < res; ++z)
            for (int y = 0; y < res; ++y)
                for (int x = 0; x < res; ++x) {
                    const glm::ivec3 v(x, y, z);
                    const bool occupied = g[at(v, size) + 3] > 0.5f;
                    inLayer += occupied && v[axis] == layer;
                    wrong += occupied != (v[axis] == layer);
                }
        QCOMPARE(inLayer, res * res);
        QCOMPARE(wrong, 0);
    }

    void tiltedPlaneHasNoHoles_data()
    {
        QTest::addColumn<glm::vec3>("normal");
        QTest::newRow("mostly y") << glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f));
        QTest::newRow("mostly x") << glm::normalize(glm::vec3(1.0f, -0.45f, 0.35f));
        QTest::newRow("diagonal") << glm::normalize(glm::vec3(1.0f, 1.0f, 1.0f));
    }
    void tiltedPlaneHasNoHoles()
    {
        QFETCH(glm::vec3, normal);
        const int res = 64;
        const float voxel = 2.0f / res, half = 0.7f;
        const glm::vec3 c0(0.013f, 0.021f, -0.007f);
        RenderScene scene = pttest::emptyScene();
        scene.materials.push_back(pttest::plainMaterial(glm::vec3(0.5f), 0.0f, 1.0f));
        addSquare(scene, c0, normal, half, 0);
        voxelize(std::move(scene), res);
        glm::ivec3 size;
        std::vector<float> g = readGrid(m_renderer->voxels().grid(), 0, &size);
        auto centreOf = [&](glm::ivec3 v) { return -1.0f + (glm::vec3(v) + 0.5f) * voxel; };
        // Every occupied voxel holds a point of the plane: its centre is at most half the
        // voxel's extent along the normal away from it.
        const float reach = 0.5f * voxel * (std::abs(normal.x) + std::abs(normal.y) + std::abs(normal.z)) + 1e-3f * voxel;
        int occupied = 0, far = 0;
        for (int z = 0; z < res; ++z)
            for (int y = 0; y < res; ++y)
                for (int x = 0; x < res; ++x) {
                    const glm::ivec3 v(x, y, z);
                    if (g[at(v, size) + 3] > 0.5f) {
                        ++occupied;
                        far += std::abs(glm::dot(centreOf(v) - c0, normal)) > reach;
                    }
                }
        QCOMPARE(far, 0);
        // No holes: each voxel column along the dominant axis that crosses the square (a voxel
        // clear of its edges) has the voxel at the crossing occupied.
        int dominant = 0;
        for (int a = 1; a < 3; ++a)
            if (std::abs(normal[a]) > std::abs(normal[dominant]))
                dominant = a;
        const int a1 = (dominant + 1) % 3, a2 = (dominant + 2) % 3;
        glm::vec3 u = glm::normalize(glm::cross(normal, std::abs(normal.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
        glm::vec3 w = glm::cross(normal, u);
        int columns = 0, holes = 0;
        for (int i = 0; i < res; ++i)
            for (int j = 0; j < res; ++j) {
                glm::vec3 p(0.0f);
                p[a1] = -1.0f + (i + 0.5f) * voxel;
                p[a2] = -1.0f + (j + 0.5f) * voxel;
                // Solve dot(p - c0, n) = 0 for the dominant coordinate.
                p[dominant] = c0[dominant] - (normal[a1] * (p[a1] - c0[a1]) + normal[a2] * (p[a2] - c0[a2])) / normal[dominant];
                const glm::vec3 d = p - c0;
                if (std::abs(glm::dot(d, u)) > half - 2.0f * voxel || std::abs(glm::dot(d, w)) > half - 2.0f * voxel)
                    continue;
                glm::ivec3 v;
                v[a1] = i;
                v[a2] = j;
                v[dominant] = int(std::floor((p[dominant] + 1.0f) / voxel));
                if (v[dominant] < 0 || v[dominant] >= res)
                    continue;
                ++columns;
                holes += !(g[at(v, size) + 3] > 0.5f);
            }
        QVERIFY2(columns > 500, qPrintable(QString::number(columns)));
        QCOMPARE(holes, 0);
        // And not a thick slab: about one voxel per column crossed.
        QVERIFY2(occupied < 3 * columns, qPrintable(QStringLiteral("%1 voxels for %2 columns").arg(occupied).arg(columns)));
    }

    void mipLevelsAverage()
    {
        RenderScene scene = pttest::emptyScene();
        shared::GpuMaterial glow = pttest::plainMaterial(glm::vec3(0.0f), 0.0f, 1.0f);
        glow.emissive = glm::vec4(0.8f, 0.4f, 0.2f, 0.0f);
        scene.materials.push_back(glow);
        scene.materials.push_back(pttest::plainMaterial(glm::vec3(0.5f), 0.0f, 1.0f));
        addSquare(scene, glm::vec3(0.1f, -0.2f, 0.05f), glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)), 0.7f, 0);
        addSquare(scene, glm::vec3(-0.3f, 0.2f, 0.1f), glm::normalize(glm::vec3(1.0f, 0.2f, -0.4f)), 0.5f, 1);
        voxelize(std::move(scene), 64, false);
        const gl::Texture& grid = m_renderer->voxels().grid();
        QCOMPARE(grid.levels(), 7); // 64 down to 1
        glm::ivec3 below;
        std::vector<float> fine = readGrid(grid, 0, &below);
        double coverage = 0.0;
        for (int level = 1; level < grid.levels(); ++level) {
            glm::ivec3 size;
            std::vector<float> coarse = readGrid(grid, level, &size);
            QCOMPARE(size, below / 2);
            double worst = 0.0;
            for (int z = 0; z < size.z; ++z)
                for (int y = 0; y < size.y; ++y)
                    for (int x = 0; x < size.x; ++x)
                        for (int c = 0; c < 4; ++c) {
                            double mean = 0.0;
                            for (int k = 0; k < 8; ++k)
                                mean += fine[at(2 * glm::ivec3(x, y, z) + glm::ivec3(k & 1, (k >> 1) & 1, k >> 2), below) + c];
                            mean /= 8.0;
                            const double got = coarse[at(glm::ivec3(x, y, z), size) + c];
                            // Half floats: 11 significant bits.
                            worst = std::max(worst, std::abs(got - mean) / (std::abs(mean) + 1e-3));
                        }
            QVERIFY2(worst < 2e-3, qPrintable(QStringLiteral("level %1: relative error %2").arg(level).arg(worst)));
            if (level == grid.levels() - 1)
                coverage = coarse[3];
            fine = std::move(coarse);
            below = size;
        }
        // The last level is the grid's mean opacity: two planes fill a small part of it.
        QVERIFY(coverage > 0.0 && coverage < 0.1);
    }

    void anisotropicMipsKeepWallsOpaque_data()
    {
        QTest::addColumn<bool>("anisotropic");
        QTest::newRow("anisotropic") << true;
        QTest::newRow("isotropic") << false;
    }
    void anisotropicMipsKeepWallsOpaque()
    {
        // A wall one voxel thick across the whole grid (normal x, voxel layer 20 of 64). Seen
        // along x it must stay opaque at every level: with plain averages it is half as opaque
        // per level (2^-k at level k), which is how light leaks through thin walls.
        QFETCH(bool, anisotropic);
        const int res = 64, layer = 20;
        RenderScene scene = pttest::emptyScene();
        scene.materials.push_back(pttest::plainMaterial(glm::vec3(0.5f), 0.0f, 1.0f));
        addSquare(scene, glm::vec3(-1.0f + (layer + 0.5f) * 2.0f / res, 0.0f, 0.0f), glm::vec3(1, 0, 0), 1.2f, 0);
        voxelize(std::move(scene), res, anisotropic);
        const VoxelizePass& v = m_renderer->voxels();
        for (int level = 1; level <= 6; ++level) {
            glm::ivec3 size;
            // Seen along +x, -x and +y (edge-on).
            const std::vector<float> px = anisotropic ? readGrid(v.anisotropic(0), level - 1, &size) : readGrid(v.grid(), level, &size);
            const std::vector<float> nx = anisotropic ? readGrid(v.anisotropic(1), level - 1, &size) : px;
            const std::vector<float> py = anisotropic ? readGrid(v.anisotropic(2), level - 1, &size) : px;
            QCOMPARE(size, glm::ivec3(res >> level));
            const int wallCell = layer >> level;
            // Edge-on, each level composites two cells of the level below along y (both hold
            // the wall) and averages them with the empty half across x: a' = (1 - (1 - a)^2) / 2.
            float edgeOn = 1.0f;
            for (int k = 0; k < level; ++k)
                edgeOn = anisotropic ? 0.5f * (1.0f - (1.0f - edgeOn) * (1.0f - edgeOn)) : 0.5f * edgeOn;
            double worst = 0.0;
            for (int z = 0; z < size.z; ++z)
                for (int y = 0; y < size.y; ++y)
                    for (int x = 0; x < size.x; ++x) {
                        const std::size_t i = at(glm::ivec3(x, y, z), size) + 3;
                        const float along = x == wallCell ? (anisotropic ? 1.0f : std::ldexp(1.0f, -level)) : 0.0f;
                        worst = std::max({worst, double(std::abs(px[i] - along)), double(std::abs(nx[i] - along)),
                                          double(std::abs(py[i] - (x == wallCell ? edgeOn : 0.0f)))});
                    }
            QVERIFY2(worst < 2e-3, qPrintable(QStringLiteral("level %1: opacity off by %2").arg(level).arg(worst)));
        }
    }

    void emittingEnclosureGivesItsRadiance()
    {
        // A closed box whose six walls emit radiance 1 (and reflect nothing) around a white
        // floor: every cone ends on an emitting wall, so the cosine-weighted radiance the floor
        // sees is 1 and its indirect light is diffuseColour + specularColour = 0.8 * 0.96 + 0.04.
        // Measured: 0.805 (0.996 of it), every frame of the temporal accumulation. It was 0.15
        // before the footprint was bounded by the height above the surface (voxel_cone.glsl)
        // and 0.67 while the directional samples' opacity was blended by squared weights (cones
        // crossing the walls at an angle saw through them).
        RenderScene scene = pttest::emptyScene();
        shared::GpuMaterial wall = pttest::plainMaterial(glm::vec3(0.0f), 0.0f, 1.0f);
        wall.emissive = glm::vec4(1.0f, 1.0f, 1.0f, 0.0f);
        wall.doubleSided = 1;
        scene.materials.push_back(wall);
        scene.materials.push_back(pttest::plainMaterial(glm::vec3(0.8f), 0.0f, 1.0f));
        for (int a = 0; a < 3; ++a)
            for (float side : {-1.0f, 1.0f}) {
                glm::vec3 n(0.0f);
                n[a] = side;
                addSquare(scene, n, -n, 1.0f, 0);
            }
        addSquare(scene, glm::vec3(0.0f, -0.5f, 0.0f), glm::vec3(0, 1, 0), 0.8f, 1);
        m_renderer->updateScene(std::move(scene), RenderChangeAll);
        RenderSettings& s = m_renderer->settings();
        s.vxgi = true;
        s.voxels = VoxelGridSettings{}; // the scene's box, 128
        const int size = 32;
        do
            m_renderer->render(lookAt({0, 0.4f, 0}, {0, -0.5f, 0}, {0, 0, -1}, 0.6f), size, size);
        while (m_renderer->needsMoreFrames());
        std::vector<float> indirect = m_renderer->readIndirect();
        const double expected = 0.8 * 0.96 + 0.04;
        double sum = 0.0, lo = 1e9, hi = 0.0;
        int n = 0;
        for (int y = 4; y < size - 4; ++y)
            for (int x = 4; x < size - 4; ++x) {
                const double v = indirect[(std::size_t(y) * size + x) * 4 + 1];
                sum += v;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
                ++n;
            }
        const double mean = sum / n;
        qInfo("enclosure: indirect mean %.4f (min %.4f, max %.4f), analytic %.4f", mean, lo, hi, expected);
        QVERIFY2(mean > 0.93 * expected && mean < 1.05 * expected, qPrintable(QString::number(mean)));
        // Uniform over the floor's middle (no pixel-to-pixel artefacts).
        QVERIFY(lo > 0.85 * mean && hi < 1.15 * mean);
        // At half render scale the cones run on a quarter of the pixels: the indirect term comes
        // back at the output's size, stretched, with the same mean.
        s.renderScale = 0.5f;
        do
            m_renderer->render(lookAt({0, 0.4f, 0}, {0, -0.5f, 0}, {0, 0, -1}, 0.6f), size, size);
        while (m_renderer->needsMoreFrames());
        indirect = m_renderer->readIndirect();
        s.renderScale = 1.0f;
        QCOMPARE(indirect.size(), std::size_t(size) * size * 4);
        double halfSum = 0.0;
        for (int y = 4; y < size - 4; ++y)
            for (int x = 4; x < size - 4; ++x)
                halfSum += indirect[(std::size_t(y) * size + x) * 4 + 1];
        qInfo("at render scale 0.5: indirect mean %.4f", halfSum / n);
        QVERIFY2(std::abs(halfSum / n - mean) < 0.05 * mean, qPrintable(QString::number(halfSum / n)));
    }

    void cornellBoxAgainstPathTracer()
    {
        ImportResult r = GltfImporter::load(LUCENT_SCENES_DIR "/cornell-box/CornellBox.glb");
        QVERIFY2(r.ok, "the shared Cornell box");
        RenderScene scene = RenderSceneBuilder::build(r.scene);
        scene.skyAmbient = scene.groundAmbient = glm::vec3(0.0f); // the path tracer's black environment
        RenderCamera camera = lookAt({-278.0f, 273.0f, 800.0f}, {-278.0f, 273.0f, -279.6f}, {0, 1, 0}, 0.6858f);
        camera.znear = 1.0f;
        camera.zfar = 5000.0f;
        const int size = 48;
        PathTraceSettings pt;
        pt.environment = glm::vec3(0.0f);
        pt.filter = PixelFilter::Box;
        std::vector<float> film = pttest::render(scene, camera, size, size, pt, 256).radianceImage();
        auto rasterImage = [&](bool vxgi, int frames = RenderSettings{}.coneTemporalFrames) {
            m_renderer->settings() = RenderSettings{};
            m_renderer->settings().vxgi = vxgi;
            m_renderer->settings().coneTemporalFrames = frames;
            m_renderer->setConeSky(glm::vec3(0.0f));
            do // every frame of the temporal accumulation, as a still viewport shows it
                m_renderer->render(camera, size, size);
            while (m_renderer->needsMoreFrames());
            // RGBA bottom-up to the film's RGB top-down.
            std::vector<float> px = m_renderer->readLinear(), rgb(std::size_t(size) * size * 3);
            for (int y = 0; y < size; ++y)
                for (int x = 0; x < size; ++x)
                    for (int c = 0; c < 3; ++c)
                        rgb[(std::size_t(size - 1 - y) * size + x) * 3 + c] = px[(std::size_t(y) * size + x) * 4 + c];
            return rgb;
        };
        m_renderer->updateScene(scene, RenderChangeAll);
        const std::vector<float> raster = rasterImage(false), vxgi = rasterImage(true), vxgiOneFrame = rasterImage(true, 1);
        // The lamp seen directly (radiance 100 in every method) is left out of the figures.
        std::vector<float> ref, rs, vx, vx1;
        for (std::size_t i = 0; i < film.size(); i += 3)
            if (std::max({film[i], film[i + 1], film[i + 2]}) < 20.0f)
                for (int c = 0; c < 3; ++c) {
                    ref.push_back(film[i + c]);
                    rs.push_back(raster[i + c]);
                    vx.push_back(vxgi[i + c]);
                    vx1.push_back(vxgiOneFrame[i + c]);
                }
        auto rmse = [&](const std::vector<float>& x) {
            double sum = 0.0;
            for (std::size_t i = 0; i < x.size(); ++i)
                sum += (double(x[i]) - ref[i]) * (double(x[i]) - ref[i]);
            return std::sqrt(sum / double(x.size()));
        };
        auto mean = [](const std::vector<float>& x) {
            double sum = 0.0;
            for (float f : x)
                sum += f;
            return sum / double(x.size());
        };
        qInfo("Cornell box %dx%d against 256 spp path traced (lamp masked): RMSE raster %.4f, vxgi %.4f; relMSE raster "
              "%.4f, vxgi %.4f; mean radiance pt %.4f, raster %.4f, vxgi %.4f",
              size, size, rmse(rs), rmse(vx), relMse(rs, ref), relMse(vx, ref), mean(ref), mean(rs), mean(vx));
        qInfo("VXGI one frame (no temporal accumulation): RMSE %.4f, relMSE %.4f, mean %.4f", rmse(vx1), relMse(vx1, ref),
              mean(vx1));
        // The lamp is an emissive quad, no punctual light: without VXGI the box is black, with
        // it the lamp's light arrives through the cones (one bounce: the path tracer's
        // interreflections are missing, so it stays darker).
        // Measured (48x48, 128 voxels, one bounce in the voxels): relMSE 0.589 -> 0.345 with
        // eight frames of turned cones (0.393 with one), mean 0.48 of the path tracer's. What
        // stays missing: further bounces; the ceiling beside the lamp is too bright (voxels emit
        // alike in every direction, so cones along the ceiling see the lamp's 100 edge-on); the
        // banding of coarse mip levels.
        QVERIFY(relMse(vx, ref) < 0.7 * relMse(rs, ref));
        QVERIFY(relMse(vx, ref) < relMse(vx1, ref)); // accumulating turned cones helps
        QVERIFY(mean(vx) > 0.4 * mean(ref) && mean(vx) < 1.1 * mean(ref));
    }

    void temporalAccumulationFollowsTheCamera()
    {
        // The Cornell box's indirect light converged at one camera, then the camera turned 5
        // degrees: the reprojected history must be closer to the converged image there than one
        // fresh frame is, and the pixels must keep their frame count across the motion.
        ImportResult r = GltfImporter::load(LUCENT_SCENES_DIR "/cornell-box/CornellBox.glb");
        QVERIFY(r.ok);
        RenderScene scene = RenderSceneBuilder::build(r.scene);
        scene.skyAmbient = scene.groundAmbient = glm::vec3(0.0f);
        m_renderer->updateScene(scene, RenderChangeAll);
        m_renderer->settings() = RenderSettings{};
        m_renderer->settings().vxgi = true;
        m_renderer->setConeSky(glm::vec3(0.0f));
        const int size = 48, frames = m_renderer->settings().coneTemporalFrames;
        auto camera = [](float yawDegrees) {
            RenderCamera c = lookAt({-278.0f, 273.0f, 800.0f}, {-278.0f, 273.0f, -279.6f}, {0, 1, 0}, 0.6858f);
            c.view = glm::rotate(glm::mat4(1.0f), glm::radians(yawDegrees), glm::vec3(0, 1, 0)) * c.view;
            c.znear = 1.0f;
            c.zfar = 5000.0f;
            return c;
        };
        auto converge = [&](const RenderCamera& c) {
            do
                m_renderer->render(c, size, size);
            while (m_renderer->needsMoreFrames());
            return m_renderer->readIndirect();
        };
        const std::vector<float> convergedB = converge(camera(5.0f));
        m_renderer->settings().coneTemporalFrames = 1;
        m_renderer->render(camera(5.0f), size, size);
        const std::vector<float> freshB = m_renderer->readIndirect();
        m_renderer->settings().coneTemporalFrames = frames;
        converge(camera(0.0f));
        QCOMPARE(m_renderer->coneTrace().accumulatedFrames(), frames);
        m_renderer->render(camera(5.0f), size, size);
        QVERIFY(m_renderer->needsMoreFrames()); // a moved view keeps refining
        QCOMPARE(m_renderer->coneTrace().accumulatedFrames(), frames); // the history followed the surface
        const std::vector<float> reprojectedB = m_renderer->readIndirect();
        m_renderer->settings().coneTemporalFrames = frames;
        const std::vector<float> convergedA = converge(camera(0.0f));
        auto rmse = [&](const std::vector<float>& x) {
            double sum = 0.0;
            for (std::size_t i = 0; i < x.size(); ++i)
                if (i % 4 != 3)
                    sum += (double(x[i]) - convergedB[i]) * (double(x[i]) - convergedB[i]);
            return std::sqrt(sum / double(x.size()));
        };
        qInfo("indirect light after a 5-degree turn, RMSE against %d frames converged there: reprojected history %.4f, "
              "one fresh frame %.4f, the image before the turn %.4f",
              frames, rmse(reprojectedB), rmse(freshB), rmse(convergedA));
        // The history moved with the view: measured 0.020 against 0.095 for one fresh frame and
        // 0.262 for the image before the turn (history left where it was).
        QVERIFY(rmse(reprojectedB) < 0.3 * rmse(convergedA));
        QVERIFY(rmse(reprojectedB) < 0.6 * rmse(freshB));
    }

    void thinWallLeak()
    {
        // VXGI's known failure: a wall of zero thickness (one voxel in the grid) between a lamp
        // and a floor. The floor beyond the wall gets no light at all in truth; what VXGI puts
        // there, against the same floor on the lamp's side, is the leak.
        RenderScene scene = pttest::emptyScene();
        shared::GpuMaterial lamp = pttest::plainMaterial(glm::vec3(0.0f), 0.0f, 1.0f);
        lamp.emissive = glm::vec4(10.0f, 10.0f, 10.0f, 0.0f);
        lamp.doubleSided = 1;
        scene.materials.push_back(lamp);
        scene.materials.push_back(pttest::plainMaterial(glm::vec3(0.8f), 0.0f, 1.0f));
        addSquare(scene, glm::vec3(0.0f), glm::vec3(1, 0, 0), 1.2f, 1);                    // the wall
        addSquare(scene, glm::vec3(-0.6f, 0.0f, 0.0f), glm::vec3(1, 0, 0), 0.3f, 0);        // lamp, facing it
        addSquare(scene, glm::vec3(-0.5f, -0.9f, 0.0f), glm::vec3(0, 1, 0), 0.45f, 1);      // lit floor
        addSquare(scene, glm::vec3(0.5f, -0.9f, 0.0f), glm::vec3(0, 1, 0), 0.45f, 1);       // floor beyond
        m_renderer->updateScene(std::move(scene), RenderChangeAll);
        m_renderer->setConeSky(glm::vec3(0.0f));
        const int size = 32;
        // Looking straight down at both floors: the left half of the image is the lit side.
        auto indirectOver = [&](float x) {
            // As a still viewport shows it: every frame of the temporal accumulation, whose
            // cones turn from frame to frame (a leak depends on the cones' azimuth).
            do
                m_renderer->render(lookAt({x, 0.0f, 0.0f}, {x, -0.9f, 0.0f}, {0, 0, -1}, 0.5f), size, size);
            while (m_renderer->needsMoreFrames());
            const std::vector<float> px = m_renderer->readIndirect();
            double sum = 0.0;
            for (int i = 0; i < size * size; ++i)
                sum += px[std::size_t(i) * 4 + 1];
            return sum / (size * size);
        };
        double leak[2] = {0.0, 0.0};
        for (bool anisotropic : {false, true}) {
            m_renderer->settings() = RenderSettings{};
            m_renderer->settings().vxgi = true;
            m_renderer->settings().voxels.anisotropic = anisotropic;
            const double lit = indirectOver(-0.5f), beyond = indirectOver(0.5f);
            qInfo("thin wall, %s mips: indirect on the lamp's side %.4f, beyond the wall %.4f (leak %.2f%%)",
                  anisotropic ? "anisotropic" : "isotropic", lit, beyond, 100.0 * beyond / lit);
            QVERIFY(lit > 0.1);
            leak[anisotropic] = beyond / lit;
        }
        // Measured over eight frames of turned cones: 14.6% isotropic, 0.87% anisotropic. It was
        // 9.8% anisotropic while the three directional samples' opacities were blended by the
        // squared direction (a wall gave a cone at 60 degrees 0.75 of its opacity per sample)
        // and each sample read one cell deep (trilinear lookups blur a one-voxel wall into
        // half-opaque cells). One cone orientation alone can read 0.8% or 17% there.
        QVERIFY2(leak[1] < 0.2 * leak[0], "anisotropic mips must leak far less than averaged ones");
        QVERIFY2(leak[1] < 0.03, "the wall must keep the lamp's light on its side");
    }
};

QTEST_GUILESS_MAIN(VxgiTest)
#include "VxgiTest.moc"
