// The traversal heat AOV: SceneBvh's counting query finds what the plain one finds, sky pixels
// cost about the root while pixels on dense geometry cost more, the heat leaves the image bit
// for bit as it was, the EXR carries it as heat.nodes and heat.triangles, and the GPU backend
// (EGL; Mesa llvmpipe in CI) counts what the CPU counts: both walk the same binary BLASes.
#include "PathTracerTestScenes.h"
#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/FilmFile.h"
#include "pathtrace/GpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <OpenImageIO/imageio.h>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>

using namespace lucent;
using namespace lucent::pttest;

namespace {

constexpr int kWidth = 64, kHeight = 48;

/// Dense spheres (tens of thousands of triangles) on the left of the view, one small sphere far
/// off on the right so that rays there enter the TLAS root's box, and sky in between.
RenderScene denseAndSky()
{
    RenderScene scene = emptyScene();
    scene.materials.push_back(lambert(glm::vec3(0.7f)));
    addSphere(scene, {-1.2f, 0.0f, 0.0f}, 0.9f, 0, 96, 192);
    addSphere(scene, {-1.0f, 0.9f, -0.5f}, 0.5f, 0, 64, 128);
    addSphere(scene, {-1.3f, -0.9f, -0.4f}, 0.5f, 0, 64, 128);
    addSphere(scene, {4.0f, 2.5f, -12.0f}, 0.2f, 0, 8, 16);
    return scene;
}

RenderCamera camera()
{
    RenderCamera c;
    c.view = glm::lookAt(glm::vec3(0.0f, 0.0f, 4.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    c.yfov = 0.9f;
    return c;
}

PathTraceSettings settings(bool heat)
{
    PathTraceSettings s;
    s.environment = glm::vec3(0.4f, 0.5f, 0.6f);
    s.maxBounces = 3;
    s.seed = 7;
    s.traversalHeat = heat;
    return s;
}

struct HeatSplit
{
    double skyNodes = 0, skyMax = 0, denseNodes = 0, denseTriangles = 0;
    int sky = 0, dense = 0;
};

/// Sky: nothing hit in the right half (where the far sphere's box puts rays inside the root);
/// dense: the big spheres.
HeatSplit split(const Film& film)
{
    const std::vector<float> heat = film.heatImage(), depth = film.depthImage();
    HeatSplit h;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const std::size_t p = std::size_t(y) * film.width() + x;
            if (depth[p] == 0.0f && x > film.width() / 2) {
                h.skyNodes += heat[p * 2];
                h.skyMax = std::max(h.skyMax, double(heat[p * 2]));
                ++h.sky;
            } else if (depth[p] > 0.0f && depth[p] < 6.0f) {
                h.denseNodes += heat[p * 2];
                h.denseTriangles += heat[p * 2 + 1];
                ++h.dense;
            }
        }
    h.skyNodes /= std::max(h.sky, 1);
    h.denseNodes /= std::max(h.dense, 1);
    h.denseTriangles /= std::max(h.dense, 1);
    return h;
}

double mean(const std::vector<float>& v, int stride, int channel)
{
    double s = 0.0;
    for (std::size_t i = channel; i < v.size(); i += stride)
        s += v[i];
    return s / double(v.size() / stride);
}

} // namespace

class TraversalHeatTest : public QObject
{
    Q_OBJECT

    static Film cpuFilm(const RenderScene& scene, bool heat, int spp)
    {
        return render(scene, camera(), kWidth, kHeight, settings(heat), spp);
    }

    /// CPU and GPU heat per pixel for the same camera rays: the same figure but where the
    /// backends' slab tests round apart on a box face (1 / direction on the GPU need not be
    /// IEEE) or a ray picks the other of two triangles on an edge.
    static void sameHeat(const char* name, const Film& cpu, const Film& gpu)
    {
        QVERIFY(gpu.hasHeat());
        const std::vector<float> c = cpu.heatImage(), g = gpu.heatImage();
        QCOMPARE(g.size(), c.size());
        std::size_t differ = 0;
        double worst = 0.0;
        for (std::size_t i = 0; i < c.size(); ++i) {
            const double d = std::abs(double(c[i]) - g[i]);
            worst = std::max(worst, d);
            differ += d > 0.5 ? 1 : 0;
        }
        const double cn = mean(c, 2, 0), gn = mean(g, 2, 0), ct = mean(c, 2, 1), gt = mean(g, 2, 1);
        const std::vector<float> depth = cpu.depthImage();
        double hitNodes = 0.0, maxNodes = 0.0;
        int hits = 0;
        for (std::size_t p = 0; p < depth.size(); ++p) {
            maxNodes = std::max(maxNodes, double(c[p * 2]));
            if (depth[p] > 0.0f) {
                hitNodes += c[p * 2];
                ++hits;
            }
        }
        std::printf("%s heat: nodes CPU %.3f GPU %.3f, triangles CPU %.3f GPU %.3f; %zu of %zu values differ by more "
                    "than 0.5 (worst %.2f); %d pixels hit, %.2f nodes there, at most %.1f\n",
                    name, cn, gn, ct, gt, differ, c.size(), worst, hits, hitNodes / std::max(hits, 1), maxNodes);
        QVERIFY2(std::abs(gn - cn) <= 0.01 * cn, qPrintable(QString::number(gn / cn)));
        QVERIFY2(std::abs(gt - ct) <= 0.01 * ct + 1e-6, qPrintable(QString::number(gt / ct)));
        QVERIFY2(differ <= c.size() / 50, qPrintable(QString::number(differ)));
    }

private slots:
    void countingQueryFindsTheSameHits()
    {
        const RenderScene scene = denseAndSky();
        SceneBvh bvh;
        bvh.build(scene);
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        int hits = 0;
        for (int i = 0; i < 20000; ++i) {
            // Aimed at the dense spheres' side of the scene, most of them hitting.
            const glm::vec3 origin(0.0f, 0.0f, 4.0f), target(-1.2f + 1.1f * u(rng), 1.5f * u(rng), 0.0f);
            const BvhRay ray{origin, target - origin};
            SceneBvhHit plain, counted;
            BvhTraversalStats stats;
            const bool a = bvh.intersectClosest(ray, plain);
            const bool b = bvh.intersectClosest(ray, counted, stats);
            QCOMPARE(b, a);
            if (!a)
                continue;
            ++hits;
            QCOMPARE(counted.t, plain.t);
            QCOMPARE(counted.instance, plain.instance);
            // A hit passes through a TLAS leaf and a BLAS leaf at least.
            QVERIFY(stats.nodes >= 2 && stats.triangles >= 1);
        }
        QVERIFY(hits > 5000);
        // A ray that misses the root's box enters no node.
        BvhTraversalStats none;
        SceneBvhHit hit;
        QVERIFY(!bvh.intersectClosest({glm::vec3(0.0f, 50.0f, 4.0f), glm::vec3(0, 1, 0)}, hit, none));
        QCOMPARE(none.nodes, 0u);
        QCOMPARE(none.triangles, 0u);
    }

    void skyCostsTheRootDenseGeometryMore()
    {
        const Film film = cpuFilm(denseAndSky(), true, 4);
        QVERIFY(film.hasHeat());
        const HeatSplit h = split(film);
        std::printf("CPU heat: sky %.2f nodes (max %.2f, %d px), dense %.2f nodes %.2f triangles (%d px)\n", h.skyNodes,
                    h.skyMax, h.sky, h.denseNodes, h.denseTriangles, h.dense);
        QVERIFY(h.sky > 100 && h.dense > 300);
        // Inside the root's box a sky ray enters the root and at most a child or two before
        // every box left is missed.
        QVERIFY2(h.skyMax <= 3.0, qPrintable(QString::number(h.skyMax)));
        QVERIFY2(h.denseNodes > 5.0 * std::max(h.skyNodes, 1.0), qPrintable(QString::number(h.denseNodes)));
        QVERIFY(h.denseTriangles >= 1.0);
    }

    void heatLeavesTheImageAsItWas()
    {
        const RenderScene scene = denseAndSky();
        const Film off = cpuFilm(scene, false, 3), on = cpuFilm(scene, true, 3);
        QVERIFY(!off.hasHeat() && on.hasHeat());
        QVERIFY(off.heatImage().empty());
        auto same = [](const std::vector<float>& a, const std::vector<float>& b) {
            return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
        };
        QVERIFY(same(off.radianceImage(), on.radianceImage()));
        QVERIFY(same(off.albedoImage(), on.albedoImage()));
        QVERIFY(same(off.depthImage(), on.depthImage()));
    }

    void exrCarriesTheHeatChannels()
    {
        const Film film = cpuFilm(denseAndSky(), true, 2);
        QTemporaryDir dir;
        const std::string path = dir.filePath("heat.exr").toStdString();
        writeFilmExr(path, film);
        auto in = OIIO::ImageInput::open(path);
        QVERIFY(in);
        const OIIO::ImageSpec spec = in->spec();
        QCOMPARE(spec.nchannels, 12);
        const int nodes = spec.channelindex("heat.nodes"), triangles = spec.channelindex("heat.triangles");
        QVERIFY(nodes >= 0 && triangles >= 0);
        std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
        QVERIFY(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
        const std::vector<float> heat = film.heatImage();
        for (std::size_t p = 0; p < heat.size() / 2; ++p) {
            QCOMPARE(pixels[p * spec.nchannels + nodes], heat[p * 2]);
            QCOMPARE(pixels[p * spec.nchannels + triangles], heat[p * 2 + 1]);
        }
        // Without heat the file keeps its ten channels.
        const std::string plain = dir.filePath("plain.exr").toStdString();
        writeFilmExr(plain, cpuFilm(denseAndSky(), false, 1));
        auto in2 = OIIO::ImageInput::open(plain);
        QVERIFY(in2);
        QCOMPARE(in2->spec().nchannels, 10);
    }

    /// lucent render --method pt --heat on both backends: the EXR has the heat channels and
    /// the two backends' heat agrees (the same seed shoots the same camera rays).
    void headlessRenderWritesHeat()
    {
        QTemporaryDir dir;
        double means[2] = {0.0, 0.0};
        for (int backend = 0; backend < 2; ++backend) {
            const QString out = dir.filePath(backend ? "gpu.exr" : "cpu.exr");
            QProcess p;
            p.start(QStringLiteral(LUCENT_BINARY), {"render", "--method", "pt", "--backend", backend ? "gpu" : "cpu",
                                                     "--spp", "2", "--max-bounces", "1", "--width", "40", "--height",
                                                     "30", "--heat", "-o", out});
            QVERIFY(p.waitForFinished(120000));
            QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
            auto in = OIIO::ImageInput::open(out.toStdString());
            QVERIFY(in);
            const OIIO::ImageSpec spec = in->spec();
            QCOMPARE(spec.nchannels, 12);
            const int nodes = spec.channelindex("heat.nodes");
            QVERIFY(nodes >= 0 && spec.channelindex("heat.triangles") >= 0);
            std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
            QVERIFY(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
            means[backend] = mean(pixels, spec.nchannels, nodes);
        }
        std::printf("lucent render --heat, default scene: mean nodes CPU %.3f GPU %.3f\n", means[0], means[1]);
        QVERIFY(means[0] > 1.0);
        QVERIFY2(std::abs(means[1] - means[0]) <= 0.01 * means[0], qPrintable(QString::number(means[1])));
    }

    void gpuCountsWhatTheCpuCounts()
    {
        std::unique_ptr<EglContext> context;
        try {
            context = std::make_unique<EglContext>();
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        qInfo("GL: %s", context->description().c_str());
        const RenderScene scene = denseAndSky();
        SceneBvh bvh;
        bvh.build(scene);
        const PathTraceSettings s = settings(true);
        const PathTraceScene pts(scene, bvh, s);
        CpuPathTracer cpu(pts, camera(), kWidth, kHeight, s);
        GpuPathTracer gpu(pts, camera(), kWidth, kHeight, s, findShaderRoot());
        for (int i = 0; i < 2; ++i) {
            cpu.renderPass();
            gpu.renderPass();
        }
        sameHeat("spheres", cpu.film(), gpu.film());
        const HeatSplit h = split(gpu.film());
        QVERIFY2(h.denseNodes > 5.0 * std::max(h.skyNodes, 1.0), qPrintable(QString::number(h.denseNodes)));

        // Shared glTF scenes: Sponza (many meshes), FlightHelmet (alpha-masked parts, whose
        // camera rays pass through and query again).
        for (const char* file : {"sponza-dabrovic/sponza.gltf", "flight-helmet/FlightHelmet.gltf"}) {
            ImportResult r = GltfImporter::load(std::string(LUCENT_SCENES_DIR "/") + file);
            if (!r.ok)
                QSKIP("shared scene not found");
            const RenderScene shared = RenderSceneBuilder::build(r.scene);
            RenderCamera view;
            if (!RenderSceneBuilder::sceneCamera(r.scene, "", &view))
                view = RenderSceneBuilder::framingCamera(shared);
            SceneBvh sharedBvh;
            sharedBvh.build(shared);
            const PathTraceScene sp(shared, sharedBvh, s);
            CpuPathTracer c(sp, view, 48, 36, s);
            GpuPathTracer g(sp, view, 48, 36, s, findShaderRoot());
            c.renderPass();
            g.renderPass();
            sameHeat(file, c.film(), g.film());
        }
    }
};

QTEST_MAIN(TraversalHeatTest)
#include "TraversalHeatTest.moc"
