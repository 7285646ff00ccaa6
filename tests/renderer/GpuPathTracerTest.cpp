// The GPU wavefront path tracer against the CPU backend: at equal samples their images differ by
// noise only (whole-image and per-region means within a few standard errors, the errors measured
// from the spread of CPU renders of different seeds), furnaces give the analytic radiance, no pixel is NaN
// or negative, and a seed gives the same image twice. Runs on the headless EGL context (Mesa
// llvmpipe in CI), at small resolutions.
#include "PathTracerTestScenes.h"
#include "ShaderRoot.h"
#include "VolumeTestScenes.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/EnvironmentMap.h"
#include "pathtrace/GpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>

using namespace lucent;
using namespace lucent::pttest;

namespace {

RenderCamera lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov)
{
    RenderCamera c;
    c.view = glm::lookAt(eye, target, up);
    c.yfov = yfov;
    return c;
}

PathTraceSettings testSettings(std::uint32_t seed)
{
    PathTraceSettings s;
    s.environment = glm::vec3(0.0f);
    s.seed = seed;
    return s;
}

/// Mean radiance (all channels) over each of n x n regions of the image.
std::vector<double> regionMeans(const std::vector<float>& image, int width, int height, int n)
{
    std::vector<double> sums(std::size_t(n) * n, 0.0);
    std::vector<int> counts(sums.size(), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t r = std::size_t(y * n / height) * n + std::size_t(x * n / width);
            const std::size_t i = (std::size_t(y) * width + x) * 3;
            sums[r] += double(image[i]) + image[i + 1] + image[i + 2];
            counts[r] += 3;
        }
    for (std::size_t r = 0; r < sums.size(); ++r)
        sums[r] /= counts[r];
    return sums;
}

double imageMean(const std::vector<float>& image)
{
    double s = 0.0;
    for (float v : image)
        s += v;
    return s / double(image.size());
}

} // namespace

class GpuPathTracerTest : public QObject
{
    Q_OBJECT
    std::unique_ptr<EglContext> m_context;

    Film renderGpu(const PathTraceScene& pts, const RenderCamera& camera, int width, int height,
                   const PathTraceSettings& s, int spp, double* seconds = nullptr)
    {
        GpuPathTracer tracer(pts, camera, width, height, s, findShaderRoot());
        // The driver compiles the kernels at their first dispatch: one pass outside the timing.
        tracer.renderPass();
        tracer.film();
        tracer.restart();
        QElapsedTimer timer;
        timer.start();
        for (int i = 0; i < spp; ++i)
            tracer.renderPass();
        Film film = tracer.film(); // waits for the GPU
        if (seconds)
            *seconds = timer.nsecsElapsed() * 1e-9;
        return film;
    }

    Film renderCpu(const PathTraceScene& pts, const RenderCamera& camera, int width, int height,
                   const PathTraceSettings& s, int spp, double* seconds = nullptr)
    {
        CpuPathTracer tracer(pts, camera, width, height, s);
        QElapsedTimer timer;
        timer.start();
        for (int i = 0; i < spp; ++i)
            tracer.renderPass();
        if (seconds)
            *seconds = timer.nsecsElapsed() * 1e-9;
        return tracer.film();
    }

    static void checkFinite(const Film& film)
    {
        for (float v : film.radianceImage())
            QVERIFY2(std::isfinite(v) && v >= 0.0f, qPrintable(QString::number(v)));
    }

    /// At the same seed both backends shoot the same camera rays, so the first-hit images
    /// (albedo through the base colour textures, normal-mapped shading normal, distance) agree
    /// but at the few pixels where rounding picks another triangle on an edge.
    static void sameFirstHits(const Film& cpu, const Film& gpu)
    {
        const std::vector<float> ca = cpu.albedoImage(), ga = gpu.albedoImage();
        const std::vector<float> cn = cpu.normalImage(), gn = gpu.normalImage();
        const std::vector<float> cd = cpu.depthImage(), gd = gpu.depthImage();
        std::size_t differ = 0;
        double worst = 0.0;
        for (std::size_t p = 0; p < cd.size(); ++p) {
            double d = std::abs(cd[p] - gd[p]) / std::max(1.0f, std::abs(cd[p]));
            for (int c = 0; c < 3; ++c)
                d = std::max({d, double(std::abs(ca[p * 3 + c] - ga[p * 3 + c])), double(std::abs(cn[p * 3 + c] - gn[p * 3 + c]))});
            if (d > 1e-3)
                ++differ;
            else
                worst = std::max(worst, d);
        }
        std::printf("  first hits: %zu of %zu pixels differ, the others within %.2g\n", differ, cd.size(), worst);
        QVERIFY2(differ <= cd.size() / 100 + 1, qPrintable(QString::number(differ)));
    }

    /// CPU (kCpuSeeds seeds) and GPU at equal samples: per region of the image, the GPU's mean
    /// against the CPU images' mean in units of the standard error the CPU images' spread gives.
    void agree(const char* name, const RenderScene& scene, const RenderCamera& camera, int width, int height,
               PathTraceSettings s, int spp)
    {
        constexpr int kCpuSeeds = 16;
        constexpr int kRegions = 4;
        SceneBvh bvh;
        bvh.build(scene);
        const PathTraceScene pts(scene, bvh, s);
        double cpuSeconds = 0.0, gpuSeconds = 0.0;
        const Film gpu = renderGpu(pts, camera, width, height, s, spp, &gpuSeconds);
        checkFinite(gpu);
        const std::vector<float> g = gpu.radianceImage();
        const std::vector<double> rg = regionMeans(g, width, height, kRegions);
        std::vector<std::vector<double>> rc;
        std::vector<double> whole;
        for (int k = 0; k < kCpuSeeds; ++k) {
            double seconds = 0.0;
            const Film cpu = renderCpu(pts, camera, width, height, s, spp, &seconds);
            cpuSeconds += seconds;
            const std::vector<float> c = cpu.radianceImage();
            if (k == 0)
                sameFirstHits(cpu, gpu);
            rc.push_back(regionMeans(c, width, height, kRegions));
            whole.push_back(imageMean(c));
            s.seed += 1000;
        }
        // z of the GPU's value against K CPU values: (g - mean) / (sd * sqrt(1 + 1/K)).
        auto zScore = [&](double gv, auto cpuValue) {
            double mean = 0.0, var = 0.0;
            for (int k = 0; k < kCpuSeeds; ++k)
                mean += cpuValue(k);
            mean /= kCpuSeeds;
            for (int k = 0; k < kCpuSeeds; ++k)
                var += (cpuValue(k) - mean) * (cpuValue(k) - mean);
            var /= kCpuSeeds - 1;
            if (var == 0.0) // noise-free (only sky): the GPU must give the same value
                return std::abs(gv - mean) <= 1e-4 * std::max(1.0, std::abs(mean)) ? 0.0 : INFINITY;
            return (gv - mean) / std::sqrt(var * (1.0 + 1.0 / kCpuSeeds));
        };
        double chi2 = 0.0, worst = 0.0;
        int noisy = 0;
        for (std::size_t r = 0; r < rg.size(); ++r) {
            const double z = zScore(rg[r], [&](int k) { return rc[k][r]; });
            bool constant = true;
            for (int k = 1; k < kCpuSeeds; ++k)
                constant = constant && rc[k][r] == rc[0][r];
            if (!constant) {
                chi2 += z * z;
                ++noisy;
            }
            if (std::getenv("LUCENT_PRINT_REGIONS")) // for a look at where the backends differ
                std::printf("  region %zu: GPU %.5f CPU %.5f z %.2f\n", r, rg[r], rc[0][r], z);
            worst = std::max(worst, std::abs(z));
        }
        chi2 /= std::max(noisy, 1);
        double cpuMean = 0.0;
        for (double w : whole)
            cpuMean += w / kCpuSeeds;
        const double zAll = zScore(imageMean(g), [&](int k) { return whole[k]; });
        const double samples = double(width) * height * spp;
        std::printf("%s %dx%d, %d spp: mean CPU %.5f (%d seeds), GPU %.5f (z %.2f); %d noisy regions: mean z^2 %.2f, worst |z| %.2f;"
                    " CPU %.0f samples/s, GPU %.0f samples/s\n",
                    name, width, height, spp, cpuMean, kCpuSeeds, imageMean(g), zAll, noisy, chi2, worst,
                    samples * kCpuSeeds / cpuSeconds, samples / gpuSeconds);
        QVERIFY2(std::abs(zAll) < 4.0, qPrintable(QString::number(zAll)));
        QVERIFY2(chi2 < 2.5, qPrintable(QString::number(chi2)));
        QVERIFY2(worst < 5.0, qPrintable(QString::number(worst)));
    }

private slots:
    void initTestCase()
    {
        try {
            m_context = std::make_unique<EglContext>();
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        qInfo("GL: %s", m_context->description().c_str());
    }

    /// The shared Cornell box and its classic camera; false when the scene is not there.
    static bool cornellBox(RenderScene& scene, RenderCamera& camera)
    {
        ImportResult r = GltfImporter::load(LUCENT_SCENES_DIR "/cornell-box/CornellBox.glb");
        if (!r.ok)
            return false;
        scene = RenderSceneBuilder::build(r.scene);
        camera = lookAt({-278.0f, 273.0f, 800.0f}, {-278.0f, 273.0f, -279.6f}, {0, 1, 0}, 0.6858f);
        return true;
    }

    void cornellBoxAgreesWithCpu()
    {
        RenderScene scene;
        RenderCamera camera;
        if (!cornellBox(scene, camera))
            QSKIP("shared Cornell box not found");
        PathTraceSettings s = testSettings(1);
        // Rare long paths to the small light make the per-region means heavy-tailed at 16 spp;
        // the firefly clamp (the same on both backends) keeps the comparison about the bulk.
        s.clampIndirect = 4.0f;
        agree("Cornell box", scene, camera, 32, 32, s, 16);
    }

    /// Shared scenes with textures (sRGB base colour, metallic-roughness, normal maps), alpha
    /// masks (shadow rays through them) and the default sun and sky.
    void texturedScenesAgreeWithCpu_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("sponza") << "sponza-dabrovic/sponza.gltf";
        QTest::newRow("flight-helmet") << "flight-helmet/FlightHelmet.gltf";
    }

    void texturedScenesAgreeWithCpu()
    {
        QFETCH(QString, file);
        ImportResult r = GltfImporter::load(std::string(LUCENT_SCENES_DIR "/") + file.toStdString());
        if (!r.ok)
            QSKIP("shared scene not found");
        const RenderScene scene = RenderSceneBuilder::build(r.scene);
        RenderCamera camera;
        if (!RenderSceneBuilder::sceneCamera(r.scene, "", &camera))
            camera = RenderSceneBuilder::framingCamera(scene);
        PathTraceSettings s;
        s.seed = 11;
        s.maxBounces = 4;
        agree(qPrintable(file), scene, camera, 40, 40, s, 8);
    }

    /// Inside a closed emissive Lambert sphere (albedo 0.8, emission 0.2) every pixel sees
    /// E / (1 - a) = 1: emissive triangles, MIS and Russian roulette on the GPU.
    void furnaceInsideEmissiveSphere()
    {
        RenderScene scene = emptyScene();
        shared::GpuMaterial m = lambert(glm::vec3(0.8f));
        m.emissive = glm::vec4(0.2f, 0.2f, 0.2f, 0.0f);
        m.doubleSided = 1;
        scene.materials.push_back(m);
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0, 16, 32);
        PathTraceSettings s = testSettings(3);
        s.maxBounces = 200;
        SceneBvh bvh;
        bvh.build(scene);
        const PathTraceScene pts(scene, bvh, s);
        const Film film = renderGpu(pts, lookAt({0, 0, 0.3f}, {0, 0, -1}, {0, 1, 0}, 1.2f), 32, 32, s, 32);
        checkFinite(film);
        const double mean = imageMean(film.radianceImage());
        std::printf("GPU emissive sphere furnace (expected 1): mean %.5f\n", mean);
        QVERIFY2(std::abs(mean - 1.0) < 0.01, qPrintable(QString::number(mean)));
    }

    /// A glossy metal and a textureless glass sphere on a Lambert floor under a point light, a sun
    /// and the environment: every light category and the BSDF's lobes on both backends.
    void mixedScenesAgreeWithCpu()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(lambert(glm::vec3(0.7f, 0.6f, 0.5f)));
        scene.materials.push_back(plainMaterial(glm::vec3(0.9f, 0.7f, 0.3f), 1.0f, 0.3f));
        shared::GpuMaterial glass = plainMaterial(glm::vec3(1.0f), 0.0f, 0.1f);
        glass.transmission = 1.0f;
        scene.materials.push_back(glass);
        addQuad(scene, {-4, 0, 4}, {4, 0, 4}, {4, 0, -4}, {-4, 0, -4}, 0);
        addSphere(scene, {-1.1f, 1, 0}, 1.0f, 1, 24, 48);
        addSphere(scene, {1.1f, 1, 0}, 1.0f, 2, 24, 48);
        shared::GpuLight point{};
        point.positionType = glm::vec4(0, 4, 2, float(LIGHT_POINT));
        point.colorIntensity = glm::vec4(20, 20, 20, 0);
        scene.lights.push_back(point);
        shared::GpuLight sun{};
        sun.positionType = glm::vec4(0, 0, 0, float(LIGHT_DIRECTIONAL));
        sun.directionRange = glm::vec4(-0.3f, -1.0f, -0.5f, 0.0f);
        sun.colorIntensity = glm::vec4(1.5f, 1.4f, 1.2f, 0);
        scene.lights.push_back(sun);
        PathTraceSettings s = testSettings(5);
        s.environment = glm::vec3(0.3f, 0.35f, 0.4f);
        agree("Spheres", scene, lookAt({0, 2, 6}, {0, 0.8f, 0}, {0, 1, 0}, 0.8f), 32, 24, s, 16);
    }

    /// The same spheres lit by an image environment (a sky with a sun-like spot, rotated, with a
    /// strength) and an emissive panel: both backends sample the map through
    /// shared/EnvironmentSampling.h and choose between it and the emission alike.
    void environmentMapAgreesWithCpu()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(lambert(glm::vec3(0.7f, 0.6f, 0.5f)));
        scene.materials.push_back(plainMaterial(glm::vec3(0.9f, 0.7f, 0.3f), 1.0f, 0.3f));
        shared::GpuMaterial glass = plainMaterial(glm::vec3(1.0f), 0.0f, 0.1f);
        glass.transmission = 1.0f;
        scene.materials.push_back(glass);
        shared::GpuMaterial panel = lambert(glm::vec3(0.0f));
        panel.emissive = glm::vec4(3.0f, 2.5f, 2.0f, 0.0f);
        scene.materials.push_back(panel);
        addQuad(scene, {-4, 0, 4}, {4, 0, 4}, {4, 0, -4}, {-4, 0, -4}, 0);
        addSphere(scene, {-1.1f, 1, 0}, 1.0f, 1, 24, 48);
        addSphere(scene, {1.1f, 1, 0}, 1.0f, 2, 24, 48);
        addQuad(scene, {-3, 0.5f, -2}, {-3, 0.5f, -1}, {-3, 1.5f, -1}, {-3, 1.5f, -2}, 3);
        const int w = 48, h = 24;
        std::vector<float> rgb;
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                float v = (j + 0.5f) / h;
                glm::vec3 c = j < h / 2 ? glm::vec3(0.3f, 0.45f, 0.8f) * (1.2f - v) : glm::vec3(0.08f, 0.06f, 0.05f);
                if (i == 30 && j == 6)
                    c += glm::vec3(300.0f, 280.0f, 250.0f);
                rgb.insert(rgb.end(), {c.x, c.y, c.z});
            }
        std::string error;
        auto map = EnvironmentMap::fromTexels(w, h, std::move(rgb), error);
        QVERIFY2(map, error.c_str());
        map->setRotation(0.9f);
        map->setStrength(0.7f);
        PathTraceSettings s = testSettings(2);
        s.environmentMap = std::make_shared<EnvironmentMap>(std::move(*map));
        s.clampIndirect = 8.0f; // the sun seen through glass makes rare bright paths
        agree("Spheres under an environment map", scene, lookAt({0, 2, 6}, {0, 0.8f, 0}, {0, 1, 0}, 0.8f), 32, 24, s, 16);
    }


    /// `lucent render --method pt --backend gpu` end to end: a linear EXR with finite pixels.
    void headlessRender()
    {
        QTemporaryDir dir;
        const QString exr = dir.filePath("gpu.exr");
        QProcess p;
        p.start(QStringLiteral(LUCENT_BINARY), {"render", QStringLiteral(LUCENT_SCENES_DIR "/cornell-box/CornellBox.glb"),
                                                 "--method", "pt", "--backend", "gpu", "--spp", "2", "--max-bounces", "2",
                                                 "--width", "24", "--height", "16", "-o", exr});
        QVERIFY(p.waitForFinished(120000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QVERIFY(p.readAllStandardOutput().contains("path traced 2 spp on the GPU"));
        auto in = OIIO::ImageInput::open(exr.toStdString());
        QVERIFY(in);
        const OIIO::ImageSpec& spec = in->spec();
        QCOMPARE(spec.width, 24);
        std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
        QVERIFY(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
        double sum = 0.0;
        for (float v : pixels) {
            QVERIFY(std::isfinite(v) && v >= -1.0f); // normals may be negative, radiance not NaN
            sum += std::abs(v);
        }
        QVERIFY(sum > 0.0);
    }

    /// KHR_materials_volume on both backends: an absorbing glass sphere holding a smaller
    /// absorbing one (nested media), a thin-walled glass sphere, and a rough index-matched
    /// absorbing sphere with a Lambert ball and a point light inside (shadow rays through a
    /// medium); then nested index-matched slabs, whose transmission is known exactly, on the GPU.
    void volumesAgreeWithCpu()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(lambert(glm::vec3(0.7f, 0.6f, 0.5f)));
        scene.materials.push_back(transmissive(1.5f, 0.2f, true, attenuationCoefficient({0.9f, 0.5f, 0.3f}, 1.0f)));
        scene.materials.push_back(transmissive(1.33f, 0.0f, true, attenuationCoefficient({0.3f, 0.6f, 0.9f}, 0.5f)));
        scene.materials.push_back(transmissive(1.5f, 0.3f, false));
        scene.materials.push_back(transmissive(1.0f, 0.3f, true, attenuationCoefficient({0.6f, 0.8f, 0.5f}, 1.0f)));
        scene.materials.push_back(lambert(glm::vec3(0.8f)));
        addQuad(scene, {-4, 0, 4}, {4, 0, 4}, {4, 0, -4}, {-4, 0, -4}, 0);
        addSphere(scene, {-1.2f, 1, 0}, 1.0f, 1, 24, 48);
        addSphere(scene, {-1.2f, 1, 0}, 0.5f, 2, 16, 32);
        addSphere(scene, {1.2f, 1, 0}, 1.0f, 3, 24, 48);
        addSphere(scene, {0, 0.75f, 1.8f}, 0.7f, 4, 24, 48);
        addSphere(scene, {0, 0.4f, 1.8f}, 0.25f, 5, 12, 24);
        shared::GpuLight inside{};
        inside.positionType = glm::vec4(0.2f, 0.95f, 1.9f, float(LIGHT_POINT));
        inside.colorIntensity = glm::vec4(2, 2, 2, 0);
        scene.lights.push_back(inside);
        shared::GpuLight sun{};
        sun.positionType = glm::vec4(0, 0, 0, float(LIGHT_DIRECTIONAL));
        sun.directionRange = glm::vec4(-0.3f, -1.0f, -0.5f, 0.0f);
        sun.colorIntensity = glm::vec4(1.5f, 1.4f, 1.2f, 0);
        scene.lights.push_back(sun);
        PathTraceSettings s = testSettings(13);
        s.environment = glm::vec3(0.3f, 0.35f, 0.4f);
        agree("Volumes", scene, lookAt({0, 2, 6}, {0, 0.8f, 0}, {0, 1, 0}, 0.8f), 32, 24, s, 16);

        const glm::vec3 sigmaA = attenuationCoefficient({0.9f, 0.7f, 0.8f}, 1.0f);
        const glm::vec3 sigmaB = attenuationCoefficient({0.5f, 0.9f, 0.6f}, 1.0f);
        RenderScene slabs = emptyScene();
        slabs.materials.push_back(transmissive(1.0f, 0.0f, true, sigmaA));
        slabs.materials.push_back(transmissive(1.0f, 0.0f, true, sigmaB));
        addSlab(slabs, 0.0f, -3.0f, 0);
        addSlab(slabs, -1.0f, -2.0f, 1);
        addBackdrop(slabs, 1.0f);
        PathTraceSettings ss = testSettings(17);
        ss.russianRouletteDepth = -1; // exact expectation: no roulette noise
        SceneBvh bvh;
        bvh.build(slabs);
        const PathTraceScene pts(slabs, bvh, ss);
        const Film film = renderGpu(pts, cameraAlongZ(1.0f), 16, 16, ss, 16);
        checkFinite(film);
        glm::dvec3 mean(0.0);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                mean += glm::dvec3(film.radiance(x, y)) / 256.0;
        const glm::dvec3 expected = glm::exp(-2.0 * glm::dvec3(sigmaA) - glm::dvec3(sigmaB));
        std::printf("GPU nested ior 1 slabs: (%.5f, %.5f, %.5f), expected (%.5f, %.5f, %.5f)\n", mean.x, mean.y, mean.z,
                    expected.x, expected.y, expected.z);
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(mean[c] - expected[c]) < 0.002 * expected[c], qPrintable(QString::number(mean[c])));
    }

    /// As on the CPU (PathTracerTest::blendedSurfacesCountTheirLightByOpacity): one sample per
    /// pixel shows a blended panel's own share exactly, and the same image as the CPU's.
    void blendedSurfacesCountTheirLightByOpacity()
    {
        for (bool lit : {false, true}) {
            const RenderScene scene = blendedPanelScene(lit);
            PathTraceSettings s = testSettings(3);
            s.maxBounces = 0;
            SceneBvh bvh;
            bvh.build(scene);
            const PathTraceScene pts(scene, bvh, s);
            const RenderCamera camera = lookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.5f);
            const std::vector<float> gpu = renderGpu(pts, camera, 16, 16, s, 1).radianceImage();
            const std::vector<float> cpu = renderCpu(pts, camera, 16, 16, s, 1).radianceImage();
            const float own = lit ? float(0.3 * 0.5 / M_PI * 2.0) : 0.3f;
            for (std::size_t i = 0; i < gpu.size(); i += 3)
                QVERIFY2(std::abs(gpu[i] - own) < 1e-5f, qPrintable(QStringLiteral("%1 against %2").arg(gpu[i]).arg(own)));
            double worst = 0.0;
            for (std::size_t i = 0; i < gpu.size(); ++i)
                worst = std::max(worst, double(std::abs(gpu[i] - cpu[i])));
            qInfo("blended panel (%s): GPU against CPU at one sample, largest difference %.2e", lit ? "lit" : "unlit", worst);
            QVERIFY(worst < 1e-4);
            // The film's per-pixel variance (the denoiser's guide) from the GPU's sums as from
            // the CPU's samples: the unlit panel's blue is 0 or 1 on each sample.
            const std::vector<float> gv = renderGpu(pts, camera, 16, 16, s, 16).luminanceVarianceImage();
            const std::vector<float> cv = renderCpu(pts, camera, 16, 16, s, 16).luminanceVarianceImage();
            QCOMPARE(gv.size(), cv.size());
            QCOMPARE(gv.size(), std::size_t(256));
            double worstVariance = 0.0, meanVariance = 0.0;
            for (std::size_t i = 0; i < gv.size(); ++i) {
                worstVariance = std::max(worstVariance, double(std::abs(gv[i] - cv[i])));
                meanVariance += cv[i] / double(cv.size());
            }
            QVERIFY2(worstVariance < 1e-5, qPrintable(QString::number(worstVariance)));
            QVERIFY2(lit ? meanVariance < 1e-9 : meanVariance > 2e-5, qPrintable(QString::number(meanVariance)));
        }
    }

    /// Ray sorting reorders the work, not the image: the Cornell box with and without it is the
    /// same image bit for bit, and each bounce's input queue is in key order (the keys of the
    /// last one read back), its keys spread over several cells and octants.
    void sortedRaysGiveTheSameImage()
    {
        RenderScene scene;
        RenderCamera camera;
        if (!cornellBox(scene, camera))
            QSKIP("shared Cornell box not found");
        PathTraceSettings s = testSettings(4);
        // Two sorts a pass; the last one's queue (the paths that hit a surface twice) is most
        // of the pixels, before Russian roulette thins it.
        s.maxBounces = 1;
        SceneBvh bvh;
        bvh.build(scene);
        const PathTraceScene pts(scene, bvh, s);
        double plainSeconds = 0.0, sortedSeconds = 0.0;
        const std::vector<float> plain = renderGpu(pts, camera, 48, 48, s, 4, &plainSeconds).radianceImage();
        s.sortRays = true;
        GpuPathTracer tracer(pts, camera, 48, 48, s, findShaderRoot());
        tracer.renderPass(); // compiled at the first dispatch, as renderGpu does
        tracer.film();
        tracer.restart();
        QElapsedTimer timer;
        timer.start();
        for (int i = 0; i < 4; ++i)
            tracer.renderPass();
        const std::vector<float> sorted = tracer.film().radianceImage();
        sortedSeconds = timer.nsecsElapsed() * 1e-9;
        QVERIFY(plain == sorted);
        QVERIFY(imageMean(sorted) > 0.0);
        const std::vector<std::uint32_t> keys = tracer.lastSortedKeys();
        std::size_t runs = 0;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            QVERIFY(keys[i] < 512u);
            if (i > 0)
                QVERIFY2(keys[i - 1] <= keys[i], qPrintable(QStringLiteral("keys %1 %2 at %3").arg(keys[i - 1]).arg(keys[i]).arg(i)));
            runs += i == 0 || keys[i] != keys[i - 1];
        }
        qInfo("ray sorting: the last bounce's %zu live paths in %zu key runs; 4 passes %.3f s sorted, %.3f s not (llvmpipe)",
              keys.size(), runs, sortedSeconds, plainSeconds);
        QVERIFY(keys.size() > 1000 && runs >= 8 && runs <= 512);
        s.sortRays = false;
        QVERIFY(GpuPathTracer(pts, camera, 8, 8, s, findShaderRoot()).lastSortedKeys().empty());
    }

    void deterministicForASeed()
    {
        RenderScene scene = emptyScene();
        shared::GpuMaterial m = lambert(glm::vec3(0.8f));
        m.emissive = glm::vec4(0.2f, 0.2f, 0.2f, 0.0f);
        m.doubleSided = 1;
        scene.materials.push_back(m);
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0, 16, 32);
        PathTraceSettings s = testSettings(9);
        SceneBvh bvh;
        bvh.build(scene);
        const PathTraceScene pts(scene, bvh, s);
        const RenderCamera camera = lookAt({0, 0, 0.3f}, {0, 0, -1}, {0, 1, 0}, 1.2f);
        const std::vector<float> a = renderGpu(pts, camera, 20, 16, s, 3).radianceImage();
        const std::vector<float> b = renderGpu(pts, camera, 20, 16, s, 3).radianceImage();
        QVERIFY(a == b);
        s.seed = 10;
        const std::vector<float> c = renderGpu(pts, camera, 20, 16, s, 3).radianceImage();
        QVERIFY(a != c);
    }
};

QTEST_GUILESS_MAIN(GpuPathTracerTest)
#include "GpuPathTracerTest.moc"
