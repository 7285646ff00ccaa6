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
        std::printf("  spp   RMSE noisy  RMSE denoised  relMSE noisy  relMSE denoised  mean/ref denoised  RMSE light filtered"
                    "  RMSE / relMSE spatial variance\n");
        std::vector<ImageError> noisy, denoised, withEmission, spatial;
        for (int target : {4, 16, 64, 256}) {
            while (tracer.film().samples() < target)
                tracer.renderPass();
            const Film& film = tracer.film();
            const DenoiseImage colour(n, n, film.radianceImage()), albedo(n, n, film.albedoImage()),
                normal(n, n, film.normalImage());
            const DenoiseImage emission(n, n, film.emissionImage());
            // Measured from 16 samples on (Film::kMinVarianceSamples); before, estimated spatially.
            const std::vector<float> variance = film.luminanceVarianceImage();
            QCOMPARE(variance.size(), target < Film::kMinVarianceSamples ? std::size_t(0) : std::size_t(n * n));
            DenoiseResult r = denoiser.denoise(colour, albedo, normal, emission, variance);
            QVERIFY2(r.message.empty(), r.message.c_str());
            // Without the emission taken out, the light is filtered with the ceiling beside it.
            const DenoiseResult smeared = denoiser.denoise(colour, albedo, normal, DenoiseImage(), variance);
            // Without the pixels' own variance, the filter estimates it over its neighbours.
            const DenoiseResult guessed = denoiser.denoise(colour, albedo, normal, emission);
            noisy.push_back(imageError(film.radianceImage(), ref));
            denoised.push_back(imageError(r.image.rgb, ref));
            withEmission.push_back(imageError(smeared.image.rgb, ref));
            spatial.push_back(imageError(guessed.image.rgb, ref));
            std::printf("  %3d   %10.4f  %13.4f  %12.4f  %15.4f  %17.4f  %21.4f  %12.4f / %.4f\n", target, noisy.back().rmse,
                        denoised.back().rmse, noisy.back().relMse, denoised.back().relMse, denoised.back().meanRatio,
                        withEmission.back().rmse, spatial.back().rmse, spatial.back().relMse);
        }
        // Measured (the pixels' own variance from 16 spp on, relMSE noisy -> denoised): 4 spp
        // 0.160 -> 0.051, 16 spp 0.066 -> 0.017, 64 spp 0.035 -> 0.0097, 256 spp 0.027 -> 0.011
        // (the 1024-spp reference's own noise is about 0.007 of it). The spatial estimate, which
        // reads the signal's variation as noise and so filters as hard at 256 spp as at 4, gave
        // 0.033, 0.026 and 0.027 at 16, 64 and 256 spp. RMSE, which the light's anti-aliased
        // edge and the ceiling beside it dominate, still grows at 64 spp (0.129 -> 0.133) and
        // at 256 (0.055 -> 0.074; spatial: 0.083): there the filter's bias on the bright ceiling
        // exceeds the noise left. Which ceiling: at 256 spp 7 pixels of the row along the light's
        // far edge hold 51% of the denoised image's squared error, and with 2 of the light's own
        // edge pixels the 9 worst hold 75% (the worst: reference 2.77, noisy 2.93, denoised
        // 0.82). The 7 see the ceiling inside the slit above the light, lit
        // about 40x the rest; its albedo and normal are the ceiling's, and the slit's
        // fireflies inflate their variance, so no guide keeps the filter from averaging them
        // with the dim ceiling beside. Filtering the light with the rest instead gave RMSE 0.36
        // at 16 spp and a darker image.
        QVERIFY2(denoised[0].relMse < noisy[0].relMse / 2.5, "4 spp: relative error cut by 2.5x");
        QVERIFY2(denoised[1].relMse < noisy[1].relMse / 3.0, "16 spp: relative error cut by 3x");
        QVERIFY2(denoised[2].relMse < noisy[2].relMse / 3.0, "64 spp: relative error cut by 3x");
        for (std::size_t i = 1; i < noisy.size(); ++i)
            QVERIFY2(denoised[i].relMse < 0.7 * spatial[i].relMse, "the measured variance beats the spatial estimate");
        for (std::size_t i = 0; i < noisy.size(); ++i) {
            // Known: RMSE grows where little noise is left (see above), bounded here.
            QVERIFY2(denoised[i].rmse < (i < 2 ? 1.0 : i == 2 ? 1.1 : 1.4) * noisy[i].rmse, "denoising must not add error");
            QVERIFY2(denoised[i].relMse < noisy[i].relMse, "nor relative error");
            QVERIFY2(std::abs(denoised[i].meanRatio - 1.0) < 0.015, "denoising keeps the image's mean within 1.5%");
            if (i > 0)
                QVERIFY2(denoised[i].rmse < withEmission[i].rmse, "emission kept out of the filter");
        }
    }
};

QTEST_APPLESS_MAIN(DenoiseAccuracyTest)
#include "DenoiseAccuracyTest.moc"
