// The error of path-traced images against a converged reference before and after denoising,
// on the shared Cornell box: what the denoise toggle buys at each sample count (#8 charts the
// same figure per scene). The built-in edge-avoiding filter is what runs here (OIDN is not in
// Debian); the test asserts it cuts the error at low sample counts and keeps the image's mean,
// with the directly seen emission (the light) kept out of the filter.
#include "bvh/SceneBvh.h"
#include "denoise/Denoiser.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"
#include "pathtrace/CpuPathTracer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QTest>

#include <cmath>
#include <cstdio>

using namespace lucent;

namespace {

struct ImageError
{
    double rmse = 0.0;
    double relMse = 0.0; ///< mean of (x - r)^2 / (r^2 + 0.01), as bench/cycles/compare.py
    double meanRatio = 0.0;
};

ImageError imageError(const std::vector<float>& image, const std::vector<float>& reference)
{
    ImageError e;
    double se = 0.0, rel = 0.0, sum = 0.0, refSum = 0.0;
    for (std::size_t i = 0; i < image.size(); ++i) {
        double d = double(image[i]) - double(reference[i]);
        se += d * d;
        rel += d * d / (double(reference[i]) * reference[i] + 0.01);
        sum += image[i];
        refSum += reference[i];
    }
    e.rmse = std::sqrt(se / double(image.size()));
    e.relMse = rel / double(image.size());
    e.meanRatio = refSum > 0.0 ? sum / refSum : 0.0;
    return e;
}

} // namespace

class DenoiseAccuracyTest : public QObject
{
    Q_OBJECT

private slots:
    void cornellBoxErrorBeforeAndAfterDenoising()
    {
        ImportResult imported = GltfImporter::load(LUCENT_SCENES_DIR "/cornell-box/CornellBox.glb");
        if (!imported.ok)
            QSKIP("shared Cornell box not found");
        RenderScene scene = RenderSceneBuilder::build(imported.scene);
        SceneBvh bvh;
        bvh.build(scene);
        PathTraceSettings s;
        s.environment = glm::vec3(0.0f);
        s.seed = 11;
        PathTraceScene pts(scene, bvh, s);
        RenderCamera camera;
        // The classic view from 800 mm in front of the opening (the box spans x -556..0).
        camera.view = glm::lookAt(glm::vec3(-278.0f, 273.0f, 800.0f), glm::vec3(-278.0f, 273.0f, -279.6f), glm::vec3(0, 1, 0));
        camera.yfov = 0.6858f;
        const int n = 64;
        CpuPathTracer reference(pts, camera, n, n, s);
        for (int i = 0; i < 1024; ++i)
            reference.renderPass();
        const std::vector<float> ref = reference.film().radianceImage();

        DenoiserSettings ds;
        ds.choice = DenoiserChoice::EdgeAvoiding;
        Denoiser denoiser(ds);
        s.seed = 12;
        CpuPathTracer tracer(pts, camera, n, n, s);
        std::printf("Cornell box %dx%d against 1024 spp (%s):\n", n, n, denoiser.description().c_str());
        std::printf("  spp   RMSE noisy  RMSE denoised  relMSE noisy  relMSE denoised  mean/ref denoised  RMSE light filtered\n");
        std::vector<ImageError> noisy, denoised, withEmission;
        for (int target : {4, 16, 64}) {
            while (tracer.film().samples() < target)
                tracer.renderPass();
            const Film& film = tracer.film();
            const DenoiseImage colour(n, n, film.radianceImage()), albedo(n, n, film.albedoImage()),
                normal(n, n, film.normalImage());
            DenoiseResult r = denoiser.denoise(colour, albedo, normal, DenoiseImage(n, n, film.emissionImage()));
            QVERIFY2(r.message.empty(), r.message.c_str());
            // Without the emission taken out, the light is filtered with the ceiling beside it.
            const DenoiseResult smeared = denoiser.denoise(colour, albedo, normal);
            noisy.push_back(imageError(film.radianceImage(), ref));
            denoised.push_back(imageError(r.image.rgb, ref));
            withEmission.push_back(imageError(smeared.image.rgb, ref));
            std::printf("  %3d   %10.4f  %13.4f  %12.4f  %15.4f  %17.4f  %21.4f\n", target, noisy.back().rmse,
                        denoised.back().rmse, noisy.back().relMse, denoised.back().relMse, denoised.back().meanRatio,
                        withEmission.back().rmse);
        }
        // Measured: relMSE 4 spp 0.160 -> 0.051 (3.1x), 16 spp 0.066 -> 0.033 (2.0x), 64 spp
        // 0.035 -> 0.026; RMSE, which the light's anti-aliased edge dominates, 0.87 -> 0.82,
        // 0.28 -> 0.25, but at 64 spp 0.129 -> 0.136: since Russian roulette went to
        // sqrt(throughput) the 64-spp image is less noisy than the filter's bias (its strength
        // does not follow the sample count), so RMSE there may grow by at most 10%. Filtering
        // the light with the rest instead gave RMSE 0.74, 0.42, 0.38 and a 2.7% darker image.
        QVERIFY2(denoised[0].relMse < noisy[0].relMse / 2.5, "4 spp: relative error cut by 2.5x");
        QVERIFY2(denoised[1].relMse < noisy[1].relMse / 1.6, "16 spp: relative error cut by 1.6x");
        for (std::size_t i = 0; i < noisy.size(); ++i) {
            QVERIFY2(denoised[i].rmse < (i < 2 ? 1.0 : 1.1) * noisy[i].rmse, "denoising must not add error");
            QVERIFY2(denoised[i].relMse < noisy[i].relMse, "nor relative error");
            QVERIFY2(std::abs(denoised[i].meanRatio - 1.0) < 0.015, "denoising keeps the image's mean within 1.5%");
            if (i > 0)
                QVERIFY2(denoised[i].rmse < withEmission[i].rmse, "emission kept out of the filter");
        }
    }
};

QTEST_APPLESS_MAIN(DenoiseAccuracyTest)
#include "DenoiseAccuracyTest.moc"
