// Accuracy of the path tracer: the shared BSDF against its own integral, white furnaces,
// analytic direct light, convergence on the Cornell box, determinism across thread counts,
// finite non-negative images on the shared scenes, and the shared headers as GLSL.
#include "PathTracerTestScenes.h"

#include "Bsdf.h"
#include "bvh/SceneBvh.h"
#include "document/RenderSceneBuilder.h"
#include "gl/ShaderSource.h"
#include "io/GltfImporter.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

using namespace lucent;
using namespace lucent::pttest;

namespace {

shared::BsdfInputs inputs(glm::vec3 base, float metallic, float roughness, float transmission = 0.0f,
                          float specularWeight = 1.0f, bool thinWalled = false)
{
    shared::BsdfInputs m;
    m.baseColor = base;
    m.metallic = metallic;
    m.alpha = std::max(roughness * roughness, BSDF_MIN_ALPHA);
    m.eta = 1.5f;
    m.specularColor = glm::vec3(1.0f);
    m.specularWeight = specularWeight;
    m.transmission = transmission;
    m.thinWalled = thinWalled;
    return m;
}

glm::vec3 directionFromCos(float mu) { return glm::vec3(std::sqrt(std::max(0.0f, 1.0f - mu * mu)), 0.0f, mu); }

/// Integral of f * |cos| over the whole sphere by the midpoint rule in (cos theta, phi), and of
/// the pdf (into pdfIntegral): the reference the sampler is held to.
glm::vec3 quadratureAlbedo(const shared::BsdfInputs& m, glm::vec3 wo, double* pdfIntegral, int n = 1024)
{
    glm::dvec3 sum(0.0);
    double pdfSum = 0.0;
    const int nPhi = n / 2;
    for (int i = 0; i < n; ++i) {
        double mu = -1.0 + 2.0 * (i + 0.5) / n;
        double s = std::sqrt(std::max(0.0, 1.0 - mu * mu));
        for (int j = 0; j < nPhi; ++j) {
            double phi = 2.0 * M_PI * (j + 0.5) / nPhi;
            glm::vec3 wi(float(s * std::cos(phi)), float(s * std::sin(phi)), float(mu));
            float pdf = 0.0f;
            glm::vec3 f = shared::bsdfEval(m, wo, wi, pdf);
            sum += glm::dvec3(f) * std::abs(mu);
            pdfSum += pdf;
        }
    }
    double dw = (2.0 / n) * (2.0 * M_PI / nPhi);
    if (pdfIntegral)
        *pdfIntegral = pdfSum * dw;
    return glm::vec3(sum * dw);
}

/// Monte Carlo estimate of the same integral through bsdfSample.
glm::vec3 sampledAlbedo(const shared::BsdfInputs& m, glm::vec3 wo, int n, int* bad)
{
    shared::Rng rng = shared::rngSeed(7u, 11u, 13u, 17u);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        glm::vec3 wi;
        float pdf = 0.0f;
        glm::vec3 u(shared::rngNext(rng), shared::rngNext(rng), shared::rngNext(rng));
        glm::vec3 w = shared::bsdfSample(m, wo, u, wi, pdf);
        if (!std::isfinite(w.x + w.y + w.z) || w.x < 0 || w.y < 0 || w.z < 0)
            ++*bad;
        else
            sum += glm::dvec3(w);
    }
    return glm::vec3(sum / double(n));
}

RenderCamera lookAt(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov)
{
    RenderCamera c;
    c.view = glm::lookAt(eye, target, up);
    c.yfov = yfov;
    return c;
}

PathTraceSettings testSettings()
{
    PathTraceSettings s;
    s.environment = glm::vec3(0.0f);
    s.filter = PixelFilter::Box;
    return s;
}

QString scenePath(const char* relative) { return QStringLiteral(LUCENT_SCENES_DIR "/") + relative; }

bool loadRenderScene(const QString& path, RenderScene& out, RenderCamera* camera = nullptr)
{
    ImportResult r = GltfImporter::load(path.toStdString());
    if (!r.ok)
        return false;
    out = RenderSceneBuilder::build(r.scene);
    if (camera && !RenderSceneBuilder::sceneCamera(r.scene, "", camera))
        *camera = RenderSceneBuilder::framingCamera(out);
    return true;
}

RenderCamera cornellCamera()
{
    // The box spans x -556..0, y 0..549, z -559..0 with the open side at z = 0: the classic
    // view from 800 mm in front of the opening.
    return lookAt({-278.0f, 273.0f, 800.0f}, {-278.0f, 273.0f, -279.6f}, {0, 1, 0}, 0.6858f);
}

double rmse(const std::vector<float>& a, const std::vector<float>& b)
{
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += double(a[i] - b[i]) * double(a[i] - b[i]);
    return std::sqrt(s / double(a.size()));
}

} // namespace

class PathTracerTest : public QObject
{
    Q_OBJECT
private slots:
    void bsdfSamplingMatchesItsIntegral_data()
    {
        QTest::addColumn<float>("metallic");
        QTest::addColumn<float>("roughness");
        QTest::addColumn<float>("transmission");
        QTest::addColumn<float>("mu");
        QTest::addColumn<float>("eta");
        QTest::addColumn<bool>("thinWalled");
        for (float mu : {0.95f, 0.5f, 0.15f}) {
            QByteArray m = QByteArray::number(mu);
            QTest::newRow("dielectric r0.5 mu" + m) << 0.0f << 0.5f << 0.0f << mu << 1.5f << false;
            QTest::newRow("metal r0.3 mu" + m) << 1.0f << 0.3f << 0.0f << mu << 1.5f << false;
            QTest::newRow("metal r1 mu" + m) << 1.0f << 1.0f << 0.0f << mu << 1.5f << false;
            QTest::newRow("half metal r0.7 mu" + m) << 0.5f << 0.7f << 0.0f << mu << 1.5f << false;
            QTest::newRow("glass r0.4 mu" + m) << 0.0f << 0.4f << 1.0f << mu << 1.5f << false;
            // From inside the glass: beyond the critical angle everything reflects.
            QTest::newRow("glass inside r0.4 mu" + m) << 0.0f << 0.4f << 1.0f << mu << 1.0f / 1.5f << false;
            // Thin-walled: transmission mirrors the reflection lobe through the surface.
            QTest::newRow("thin glass r0.4 mu" + m) << 0.0f << 0.4f << 1.0f << mu << 1.5f << true;
            QTest::newRow("thin half glass r0.5 mu" + m) << 0.0f << 0.5f << 0.5f << mu << 1.5f << true;
            // Index-matched (ior 1) volume: the same lobe, since no refraction half vector exists.
            QTest::newRow("index-matched r0.4 mu" + m) << 0.0f << 0.4f << 1.0f << mu << 1.0f << false;
        }
    }

    /// The sampler, eval and pdf agree: the Monte Carlo estimate through bsdfSample equals the
    /// quadrature of bsdfEval * cos, the pdf integrates to at most 1, and no sample is bad.
    void bsdfSamplingMatchesItsIntegral()
    {
        QFETCH(float, metallic);
        QFETCH(float, roughness);
        QFETCH(float, transmission);
        QFETCH(float, mu);
        QFETCH(float, eta);
        QFETCH(bool, thinWalled);
        shared::BsdfInputs m = inputs(glm::vec3(0.9f, 0.6f, 0.3f), metallic, roughness, transmission, 1.0f, thinWalled);
        m.eta = eta;
        glm::vec3 wo = directionFromCos(mu);
        double pdfIntegral = 0.0;
        // Narrow lobes need a finer grid.
        glm::vec3 q = quadratureAlbedo(m, wo, &pdfIntegral, roughness < 0.1f ? 4096 : 1024);
        int bad = 0;
        glm::vec3 s = sampledAlbedo(m, wo, 400000, &bad);
        QCOMPARE(bad, 0);
        QVERIFY2(pdfIntegral <= 1.01 && pdfIntegral > 0.5, qPrintable(QString::number(pdfIntegral)));
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(s[c] - q[c]) <= 0.01f + 0.01f * q[c],
                     qPrintable(QString("channel %1: sampled %2, quadrature %3").arg(c).arg(s[c]).arg(q[c])));
        // Energy is never created; radiance leaving a denser medium grows by 1 / eta^2 (it is
        // spread over a narrower cone), so that is the bound from inside glass.
        float bound = 1.005f / std::min(eta * eta, 1.0f);
        QVERIFY2(shared::maxComponent(q) <= bound, qPrintable(QString::number(shared::maxComponent(q))));
    }

    /// White furnace for the lobes alone: Lambert returns all its energy, smooth GGX nearly all,
    /// rough GGX loses what single scattering misses (the numbers are printed for the record).
    void bsdfFurnace()
    {
        for (float mu : {1.0f, 0.5f, 0.1f}) {
            glm::vec3 wo = directionFromCos(mu);
            glm::vec3 lam = quadratureAlbedo(inputs(glm::vec3(1.0f), 0.0f, 1.0f, 0.0f, 0.0f), wo, nullptr);
            QVERIFY2(std::abs(lam.x - 1.0f) < 2e-3f, qPrintable(QString::number(lam.x)));
            int bad = 0;
            // Narrow lobes fall between quadrature nodes: the sampler (checked above) integrates them.
            float smooth = sampledAlbedo(inputs(glm::vec3(1.0f), 1.0f, 0.2f), wo, 400000, &bad).x;
            float rough = quadratureAlbedo(inputs(glm::vec3(1.0f), 1.0f, 1.0f), wo, nullptr).x;
            std::printf("GGX metal furnace mu %.1f: roughness 0.2 albedo %.4f, roughness 1 albedo %.4f (loss %.1f%%)\n",
                        mu, smooth, rough, 100.0 * (1.0 - rough));
            // Even a narrow lobe loses some energy at grazing view (masking), ~7% at mu 0.1.
            QVERIFY2(smooth > (mu < 0.2f ? 0.9f : 0.97f) && smooth <= 1.002f, qPrintable(QString::number(smooth)));
            // At alpha 1 the GGX distribution is 1/pi and, seen along the normal, the albedo of
            // single scattering is the integral of mu / (1 + mu): 1 - ln 2 (a 69% loss). Off the
            // normal less is lost (the masking of wo is no worse, wi sees more of the lobe).
            if (mu == 1.0f)
                QVERIFY2(std::abs(rough - (1.0f - std::log(2.0f))) < 2e-3f, qPrintable(QString::number(rough)));
            else
                QVERIFY2(rough > 1.0f - std::log(2.0f) && rough < 0.9f, qPrintable(QString::number(rough)));
            // A dielectric over white Lambert. glTF's fresnel_mix weights the diffuse base by
            // 1 - F at the half vector of wo and wi, not by what the specular layer reflects
            // towards wo, so towards grazing view it returns more than arrives: measured 1.011
            // at mu 0.5 and 1.110 at mu 0.1 (roughness 0.5), as the specification's formula does.
            float dielectric = quadratureAlbedo(inputs(glm::vec3(1.0f), 0.0f, 0.5f), wo, nullptr).x;
            std::printf("dielectric (roughness 0.5) over white Lambert, mu %.1f: albedo %.4f\n", mu, dielectric);
            QVERIFY2(dielectric > 0.95f && dielectric <= (mu < 0.2f ? 1.12f : 1.015f), qPrintable(QString::number(dielectric)));
        }
    }

    /// Thin-walled transmission is the reflection lobe mirrored through the surface: white thin
    /// glass returns exactly what white metal of its roughness does (F reflected, 1 - F
    /// transmitted); the same random numbers give the reflected direction and, mirrored through
    /// the surface plane, the transmitted one; smooth, it passes light straight on (wi = -wo, no
    /// refraction) with 1 - F0 = 0.96 of it at normal view for ior 1.5.
    void thinWalledBsdf()
    {
        for (float roughness : {0.3f, 0.6f})
            for (float mu : {1.0f, 0.5f, 0.2f}) {
                glm::vec3 wo = directionFromCos(mu);
                float thin = quadratureAlbedo(inputs(glm::vec3(1.0f), 0.0f, roughness, 1.0f, 1.0f, true), wo, nullptr).x;
                float metal = quadratureAlbedo(inputs(glm::vec3(1.0f), 1.0f, roughness), wo, nullptr).x;
                QVERIFY2(std::abs(thin - metal) < 2e-3f, qPrintable(QString("r %1 mu %2: thin %3, metal %4").arg(roughness).arg(mu).arg(thin).arg(metal)));
            }
        shared::Rng rng = shared::rngSeed(3u, 5u, 7u, 9u);
        const shared::BsdfInputs rough = inputs(glm::vec3(1.0f), 0.0f, 0.5f, 1.0f, 1.0f, true);
        for (int i = 0; i < 1000; ++i) {
            const glm::vec3 wo = directionFromCos(0.1f + 0.9f * shared::rngNext(rng));
            const glm::vec2 uv = shared::rngNext2(rng);
            glm::vec3 reflected, transmitted;
            float pdfR = 0.0f, pdfT = 0.0f;
            shared::bsdfSample(rough, wo, glm::vec3(0.0f, uv.x, uv.y), reflected, pdfR); // lobe 0: reflection
            shared::bsdfSample(rough, wo, glm::vec3(0.999999f, uv.x, uv.y), transmitted, pdfT); // the last: transmission
            if (pdfR > 0.0f)
                QVERIFY2(pdfT > 0.0f && glm::length(transmitted - glm::vec3(reflected.x, reflected.y, -reflected.z)) < 1e-5f,
                         qPrintable(QString("sample %1").arg(i)));
        }
        const shared::BsdfInputs smooth = inputs(glm::vec3(1.0f), 0.0f, 0.0f, 1.0f, 1.0f, true);
        for (float mu : {1.0f, 0.6f, 0.25f}) {
            const glm::vec3 wo = directionFromCos(mu);
            double through = 0.0;
            int transmitted = 0, straight = 0;
            const int n = 200000;
            for (int i = 0; i < n; ++i) {
                glm::vec3 wi;
                float pdf = 0.0f;
                glm::vec3 u(shared::rngNext(rng), shared::rngNext(rng), shared::rngNext(rng));
                glm::vec3 w = shared::bsdfSample(smooth, wo, u, wi, pdf);
                if (wi.z < 0.0f && pdf > 0.0f) {
                    ++transmitted;
                    through += w.x;
                    // Within 0.05 rad of wo's own line (GGX's long tail leaves 0.4% outside even at
                    // the narrowest width; refraction would bend it by 0.36 rad at mu 0.6, 0.62 at 0.25).
                    straight += glm::dot(wi, -wo) > std::cos(0.05f);
                }
            }
            std::printf("smooth thin-walled glass, mu %.2f: %.2f%% of the transmitted samples within 0.05 rad of -wo\n", mu,
                        100.0 * straight / transmitted);
            QVERIFY(transmitted > n / 2);
            QVERIFY2(straight > 0.99 * transmitted, qPrintable(QString::number(double(straight) / transmitted)));
            if (mu == 1.0f)
                QVERIFY2(std::abs(through / n - 0.96) < 2e-3, qPrintable(QString::number(through / n)));
        }
    }

    /// A convex white Lambert sphere under a uniform environment shows the environment: every
    /// pixel, sphere or background, equals its radiance.
    void furnaceLambertSphere()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(lambert(glm::vec3(1.0f)));
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0);
        PathTraceSettings s = testSettings();
        s.environment = glm::vec3(0.5f);
        Film film = render(scene, lookAt({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 0.7f), 48, 48, s, 64);
        double sum = 0.0, worst = 0.0;
        for (float v : film.radianceImage()) {
            sum += v;
            worst = std::max(worst, std::abs(double(v) - 0.5));
        }
        // The auxiliary images: albedo 1 and a unit normal facing the camera on the sphere, the
        // distance to it; zero where the ray escapes.
        std::vector<float> albedo = film.albedoImage(), normal = film.normalImage(), depth = film.depthImage();
        const int c = 24 * 48 + 24;
        QCOMPARE(albedo[c * 3], 1.0f);
        QVERIFY(std::abs(normal[c * 3 + 2] - 1.0f) < 1e-3f);
        QVERIFY(std::abs(depth[c] - 3.0f) < 0.01f);
        QCOMPARE(albedo[0], 0.0f);
        QCOMPARE(depth[0], 0.0f);
        double mean = sum / (48.0 * 48.0 * 3.0);
        std::printf("Lambert furnace (exterior, env 0.5): mean %.5f, worst pixel off by %.4f\n", mean, worst);
        QVERIFY2(std::abs(mean - 0.5) < 0.0025, qPrintable(QString::number(mean)));
        // Light sampling by the cosine matches Lambert exactly: hardly any noise is left.
        QVERIFY2(worst < 0.02, qPrintable(QString::number(worst)));
    }

    /// Inside a closed emissive sphere of albedo a with emission E, every point sees
    /// E / (1 - a) after infinitely many bounces: tests bounces, MIS against emissive triangles
    /// and Russian roulette together.
    void furnaceInsideEmissiveSphere()
    {
        RenderScene scene = emptyScene();
        shared::GpuMaterial m = lambert(glm::vec3(0.8f));
        m.emissive = glm::vec4(0.2f, 0.2f, 0.2f, 0.0f);
        m.doubleSided = 1;
        scene.materials.push_back(m);
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0, 16, 32);
        PathTraceSettings s = testSettings();
        s.maxBounces = 200;
        Film film = render(scene, lookAt({0, 0, 0.3f}, {0, 0, -1}, {0, 1, 0}, 1.2f), 32, 32, s, 32);
        double sum = 0.0;
        for (float v : film.radianceImage())
            sum += v;
        double mean = sum / (32.0 * 32.0 * 3.0);
        std::printf("Emissive sphere furnace (albedo 0.8, E 0.2, expected 1): mean %.5f\n", mean);
        QVERIFY2(std::abs(mean - 1.0) < 0.01, qPrintable(QString::number(mean)));
    }

    /// A rough white metal sphere under a uniform environment shows the GGX directional albedo:
    /// the centre of the sphere (view along the normal) matches the quadrature of the BSDF, and
    /// the measured loss is what single scattering loses.
    void furnaceGgxSphere()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(plainMaterial(glm::vec3(1.0f), 1.0f, 1.0f));
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0);
        PathTraceSettings s = testSettings();
        s.environment = glm::vec3(1.0f);
        const int n = 49;
        // The centre 5 x 5 pixels see the sphere within 1 degree of its normal.
        auto centre = [&](const Film& film) {
            double c = 0.0;
            for (int y = n / 2 - 2; y <= n / 2 + 2; ++y)
                for (int x = n / 2 - 2; x <= n / 2 + 2; ++x)
                    c += film.radiance(x, y).x / 25.0;
            return c;
        };
        double rough = centre(render(scene, lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 0.45f), n, n, s, 256));
        double expected = 1.0 - std::log(2.0);
        std::printf("GGX furnace sphere (metal, roughness 1): centre %.4f, analytic albedo at normal view %.4f (loss %.1f%%)\n",
                    rough, expected, 100.0 * (1.0 - rough));
        QVERIFY2(std::abs(rough - expected) < 0.01, qPrintable(QString::number(rough)));
        // Smooth metal keeps nearly everything.
        scene.materials[0].roughness = 0.2f;
        double smooth = centre(render(scene, lookAt({0, 0, 6}, {0, 0, 0}, {0, 1, 0}, 0.45f), n, n, s, 256));
        int bad = 0;
        double sampled = sampledAlbedo(inputs(glm::vec3(1.0f), 1.0f, 0.2f), glm::vec3(0, 0, 1), 400000, &bad).x;
        std::printf("GGX furnace sphere (metal, roughness 0.2): centre %.4f, BSDF albedo %.4f\n", smooth, sampled);
        QVERIFY2(std::abs(smooth - sampled) < 0.01, qPrintable(QString::number(smooth)));
    }

    /// A clear glass sphere under a uniform environment disappears: refraction in and out,
    /// total internal reflection inside and the radiance scaling by eta^2 must all balance.
    /// What remains is rough-microfacet single-scattering loss (printed).
    void furnaceGlassSphere()
    {
        RenderScene scene = emptyScene();
        shared::GpuMaterial glass = plainMaterial(glm::vec3(1.0f), 0.0f, 0.1f);
        glass.transmission = 1.0f;
        glass.volume = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); // a clear volume: refraction, no absorption
        scene.materials.push_back(glass);
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0);
        PathTraceSettings s = testSettings();
        s.environment = glm::vec3(1.0f);
        s.maxBounces = 64;
        const int n = 32;
        Film film = render(scene, lookAt({0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 0.6f), n, n, s, 64);
        double sum = 0.0;
        int count = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                float dx = (x + 0.5f) / n - 0.5f, dy = (y + 0.5f) / n - 0.5f;
                if (dx * dx + dy * dy < 0.3f * 0.3f) { // well inside the silhouette
                    sum += film.radiance(x, y).y;
                    ++count;
                }
            }
        double mean = sum / count;
        std::printf("Glass sphere furnace (roughness 0.1, ior 1.5, env 1): mean %.4f over %d pixels\n", mean, count);
        QVERIFY2(std::abs(mean - 1.0) < 0.03, qPrintable(QString::number(mean)));
    }

    /// Texture lookups: sRGB decoded before bilinear filtering, wrap modes.
    void textureSampling()
    {
        RenderScene scene = emptyScene();
        auto texels = std::make_shared<std::vector<std::uint8_t>>(std::vector<std::uint8_t>{0, 0, 0, 255, 255, 188, 255, 0});
        RenderTexture t;
        t.width = 2;
        t.height = 1;
        t.rgba = texels;
        t.data = texels->data();
        t.srgb = true;
        scene.textures.push_back(t);
        t.srgb = false;
        t.wrapS = 0x812F; // clamp to edge
        scene.textures.push_back(t);
        SceneBvh bvh;
        bvh.build(scene);
        PathTraceScene pts(scene, bvh, testSettings());
        QCOMPARE(pts.sampleTexture(0, {0.25f, 0.5f}).x, 0.0f);
        QCOMPARE(pts.sampleTexture(0, {0.75f, 0.5f}).x, 1.0f);
        QVERIFY(std::abs(pts.sampleTexture(0, {0.75f, 0.5f}).y - 0.5029f) < 1e-3f); // sRGB 188
        QVERIFY(std::abs(pts.sampleTexture(0, {0.5f, 0.5f}).x - 0.5f) < 1e-6f);     // linear halfway
        QVERIFY(std::abs(pts.sampleTexture(0, {0.5f, 0.5f}).w - 0.5f) < 1e-2f);     // alpha stays linear
        QVERIFY(std::abs(pts.sampleTexture(0, {1.0f, 0.5f}).x - 0.5f) < 1e-6f);     // repeat wraps to texel 0
        QCOMPARE(pts.sampleTexture(1, {1.0f, 0.5f}).x, 1.0f);                        // clamp does not
        QCOMPARE(pts.sampleTexture(1, {-3.0f, 0.5f}).x, 0.0f);
        QCOMPARE(pts.sampleTexture(5, {0.0f, 0.0f}), glm::vec4(1.0f));               // no texture: white
    }

    /// surface(): the base colour texture through KHR_texture_transform and a normal map
    /// through the vertex tangent frame.
    void surfaceMaterialLookups()
    {
        RenderScene scene = emptyScene();
        // Left texel black, right texel white; a normal map tilted towards +u (tangent space x).
        auto colour = std::make_shared<std::vector<std::uint8_t>>(std::vector<std::uint8_t>{0, 0, 0, 255, 255, 255, 255, 255});
        glm::vec3 tilted = glm::normalize(glm::vec3(0.5f, 0.0f, 1.0f));
        auto toByte = [](float v) { return std::uint8_t(std::lround((v * 0.5f + 0.5f) * 255.0f)); };
        auto normals = std::make_shared<std::vector<std::uint8_t>>(
            std::vector<std::uint8_t>{toByte(tilted.x), toByte(tilted.y), toByte(tilted.z), 255});
        RenderTexture t;
        t.width = 2;
        t.height = 1;
        t.rgba = colour;
        t.data = colour->data();
        t.magFilter = 0x2600; // nearest: one texel or the other
        scene.textures.push_back(t);
        t.width = 1;
        t.rgba = normals;
        t.data = normals->data();
        scene.textures.push_back(t);
        shared::GpuMaterial m = lambert(glm::vec3(1.0f));
        m.baseColorTexture = 0;
        m.normalTexture = 1;
        // Shift u by half: uv 0.25 reads the right (white) texel.
        m.uvTransform[TEXTURE_SLOT_BASE_COLOR * 2] = glm::vec4(1, 0, 0.5f, 0);
        scene.materials.push_back(m);
        // A quad in the xz plane facing +y, u along +x.
        addQuad(scene, {0, 0, 0}, {1, 0, 0}, {1, 0, -1}, {0, 0, -1}, 0);
        for (RenderVertex& v : scene.vertices)
            v.tangent = glm::vec4(1, 0, 0, 1);
        SceneBvh bvh;
        bvh.build(scene);
        PathTraceScene pts(scene, bvh, testSettings());
        BvhRay ray{{0.25f, 1.0f, -0.5f}, {0, -1, 0}};
        SceneBvhHit hit;
        QVERIFY(bvh.intersectClosest(ray, hit));
        PathTraceSurface surface;
        pts.surface(hit, surface);
        QCOMPARE(surface.baseColor, glm::vec3(1.0f));
        QVERIFY(glm::length(surface.geometricNormal - glm::vec3(0, 1, 0)) < 1e-5f);
        glm::vec3 expected = glm::normalize(glm::vec3(tilted.x, tilted.z, 0.0f));
        QVERIFY2(glm::length(surface.shadingNormal - expected) < 0.02f,
                 qPrintable(QString("%1 %2 %3").arg(surface.shadingNormal.x).arg(surface.shadingNormal.y).arg(surface.shadingNormal.z)));
        ray.origin.x = 0.75f; // reads the left texel after the shift
        hit = SceneBvhHit{};
        QVERIFY(bvh.intersectClosest(ray, hit));
        pts.surface(hit, surface);
        QCOMPARE(surface.baseColor, glm::vec3(0.0f));
    }

    /// The firefly clamp limits what one indirect sample adds, and only darkens.
    void fireflyClamp()
    {
        RenderScene scene;
        if (!loadRenderScene(scenePath("cornell-box/CornellBox.glb"), scene))
            QSKIP("shared Cornell box not found");
        PathTraceSettings s = testSettings();
        std::vector<float> plain = render(scene, cornellCamera(), 24, 24, s, 4).radianceImage();
        s.clampIndirect = 0.5f;
        std::vector<float> clamped = render(scene, cornellCamera(), 24, 24, s, 4).radianceImage();
        double a = 0.0, b = 0.0;
        for (std::size_t i = 0; i < plain.size(); ++i) {
            a += plain[i];
            b += clamped[i];
        }
        QVERIFY2(b < a, qPrintable(QString("%1 %2").arg(a).arg(b)));
        QVERIFY(b > 0.3 * a);
    }

    /// The film's per-pixel variance of the mean luminance (what the built-in denoiser filters
    /// by): a pixel alternating between luminance 1 and 3 over 16 samples has sample variance
    /// 16/15 and so 1/15 for its mean; a constant pixel 0; fewer than 16 samples give none.
    void filmMeasuresEachPixelsVariance()
    {
        Film film(2, 1);
        for (int i = 0; i < 16; ++i) {
            QCOMPARE(film.luminanceVarianceImage().empty(), true);
            film.add(0, 0, glm::vec3(i % 2 ? 3.0f : 1.0f), glm::vec3(0.5f), glm::vec3(0, 0, 1), 1.0f);
            film.add(1, 0, glm::vec3(0.25f), glm::vec3(0.5f), glm::vec3(0, 0, 1), 1.0f);
            film.finishPass();
        }
        const std::vector<float> v = film.luminanceVarianceImage();
        QCOMPARE(v.size(), std::size_t(2));
        QVERIFY2(std::abs(v[0] - 1.0f / 15.0f) < 1e-6f, qPrintable(QString::number(v[0])));
        QVERIFY(std::abs(v[1]) < 1e-7f);
        film.clear();
        QVERIFY(film.luminanceVarianceImage().empty());
    }

    /// A surface of partial coverage (alpha blend) adds its own light by its opacity on every
    /// path that meets it, and the path goes on through it or off it by opacity: one sample per
    /// pixel already shows the panel's share exactly (0.3 of its red, or of its sunlit Lambert
    /// radiance), and only what lies behind is sampled. Choosing first (the panel whole or not
    /// at all) gave 0 or the whole panel per sample, and a glint on FlightHelmet's lenses
    /// (opacity 0.14) 1/0.14 of its worth on few paths.
    void blendedSurfacesCountTheirLightByOpacity()
    {
        for (bool lit : {false, true}) {
            const RenderScene scene = blendedPanelScene(lit);
            PathTraceSettings s = testSettings();
            s.maxBounces = 0;
            const RenderCamera camera = lookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 0.5f);
            const Film one = render(scene, camera, 16, 16, s, 1);
            const Film many = render(scene, camera, 16, 16, s, 256);
            const std::vector<float> a = one.radianceImage(), b = many.radianceImage();
            const float own = lit ? float(0.3 * 0.5 / M_PI * 2.0) : 0.3f;
            double behind = 0.0;
            for (std::size_t i = 0; i < a.size(); i += 3) {
                // The panel's share is in red (lit: every channel) of every one-sample pixel.
                QVERIFY2(std::abs(a[i] - own) < 1e-5f, qPrintable(QStringLiteral("%1 against %2").arg(a[i]).arg(own)));
                if (lit) {
                    QVERIFY(std::abs(a[i + 1] - own) < 1e-5f && std::abs(a[i + 2] - own) < 1e-5f);
                } else {
                    // Blue: the wall seen through (1) or not (0) on the one sample...
                    QVERIFY2(a[i + 2] == 0.0f || std::abs(a[i + 2] - 1.0f) < 1e-6f, qPrintable(QString::number(a[i + 2])));
                    QVERIFY(std::abs(b[i] - own) < 1e-5f);
                    behind += b[i + 2];
                }
            }
            // ...and 0.7 of it over many.
            if (!lit) {
                behind /= double(a.size() / 3);
                qInfo("blended panel: red %.6f on one sample per pixel (0.3), blue %.4f over 256 (0.7)", a[0], behind);
                QVERIFY(std::abs(behind - 0.7) < 0.01);
            }
        }
    }

    /// A 0.5-albedo Lambert plane 1 m under a 1 cd point light: L = albedo / pi * I cos / d^2
    /// at every pixel (0.159155 straight below); and under a 2 lux sun at 60 degrees.
    void lambertPlaneUnderPunctualLights()
    {
        // Cases: point light, sun, spot light (cone 0.3 to 0.6 rad), point light seen through a
        // thin lens focused on the plane (in focus, so the same image).
        for (int kind = 0; kind < 4; ++kind) {
            const int type = kind == 1 ? LIGHT_DIRECTIONAL : kind == 2 ? LIGHT_SPOT : LIGHT_POINT;
            const float cosOuter = std::cos(0.6f), cosInner = std::cos(0.3f);
            RenderScene scene = emptyScene();
            scene.materials.push_back(lambert(glm::vec3(0.5f)));
            addQuad(scene, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}, {-10, 0, -10}, 0);
            shared::GpuLight l{};
            glm::vec3 sunDir = glm::normalize(glm::vec3(std::sin(1.0471976f), -std::cos(1.0471976f), 0.0f));
            l.positionType = glm::vec4(0, 1, 0, float(type));
            l.directionRange = glm::vec4(type == LIGHT_DIRECTIONAL ? sunDir : glm::vec3(0, -1, 0), 0.0f);
            l.colorIntensity = glm::vec4(glm::vec3(type == LIGHT_DIRECTIONAL ? 2.0f : 1.0f), 0.0f);
            l.cone = type == LIGHT_SPOT ? glm::vec4(cosOuter, 1.0f / (cosInner - cosOuter), 1.0f, 0.0f) : glm::vec4(-1.0f, 1.0f, 1.0f, 0.0f);
            scene.lights.push_back(l);
            PathTraceSettings s = testSettings();
            s.maxBounces = 0;
            if (kind == 3) {
                s.apertureRadius = 0.2f;
                s.focusDistance = 3.0f;
            }
            const int n = 65;
            const float yfov = 1.0f;
            glm::vec3 eye(0, 3, 0);
            Film film = render(scene, lookAt(eye, {0, 0, 0}, {0, 0, -1}, yfov), n, n, s, 64);
            double worst = 0.0, meanError = 0.0;
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    // The analytic radiance averaged over the pixel's footprint (box filter).
                    double expected = 0.0;
                    for (int sy = 0; sy < 8; ++sy)
                        for (int sx = 0; sx < 8; ++sx) {
                            float th = std::tan(0.5f * yfov);
                            float px = (2.0f * (x + (sx + 0.5f) / 8) / n - 1.0f) * th;
                            float pz = (2.0f * (y + (sy + 0.5f) / 8) / n - 1.0f) * th;
                            glm::vec3 p = eye + 3.0f * glm::vec3(px, -1.0f, pz);
                            glm::vec3 to = glm::vec3(0, 1, 0) - p;
                            double d2 = glm::dot(to, to);
                            double spot = 1.0;
                            if (type == LIGHT_SPOT) {
                                double t = std::clamp((to.y / std::sqrt(d2) - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
                                spot = t * t;
                            }
                            expected += (type == LIGHT_DIRECTIONAL ? 0.5 / M_PI * 2.0 * 0.5 : 0.5 / M_PI * (to.y / std::sqrt(d2)) / d2 * spot) / 64.0;
                        }
                    double got = film.radiance(x, y).y;
                    // Relative error, against a tenth of the peak where the spot fades to zero.
                    double scale = std::max(expected, 0.1 * 0.159155);
                    worst = std::max(worst, std::abs(got - expected) / scale);
                    meanError += std::abs(got - expected) / scale / (n * n);
                    if (x == n / 2 && y == n / 2 && kind == 0)
                        std::printf("point light plane, below the light: %.6f (analytic 0.159155 at the centre, %.6f over the pixel)\n",
                                    got, expected);
                }
            const char* names[] = {"point light", "sun", "spot light", "point light, thin lens in focus"};
            std::printf("%s: relative error mean %.4f%%, worst %.4f%%\n", names[kind],
                        100.0 * meanError, 100.0 * worst);
            // What is left is the noise of where in its footprint each sample landed.
            // (the spot's cone edge is steep within a pixel: its jitter noise is larger there)
            QVERIFY2(worst < (type == LIGHT_SPOT ? 0.1 : 0.015), qPrintable(QString::number(worst)));
            QVERIFY2(meanError < 0.003, qPrintable(QString::number(meanError)));
        }
    }

    /// The sampler's promise: for any key, a pixel's first 2^k samples of a pair of dimensions
    /// form a (0,k,2)-net (exactly one point in every elementary interval of area 2^-k, of every
    /// shape), and every aligned block of 2^k samples after them does too. Independent random
    /// numbers fail this almost surely.
    void stratifiedSamplesAreNets()
    {
        // The closed form against the generator matrix's loop, on small indices and on the
        // full 32-bit scrambled ones stratified2D passes it.
        for (std::uint32_t i = 0; i < 4096; i += 37)
            QCOMPARE(shared::sobolSecondDimensionReversed(i), shared::reverseBits(shared::sobolSecondDimension(i)));
        for (std::uint32_t i = 0, x = 1u; i < 100000; ++i, x = shared::pcgHash(x))
            QCOMPARE(shared::sobolSecondDimensionReversed(x), shared::reverseBits(shared::sobolSecondDimension(x)));
        // The two-step key is the one-step key.
        for (std::uint32_t pixel : {0u, 77u, 123456u})
            for (std::uint32_t bounce : {0u, 3u, PT_CAMERA_BOUNCE})
                for (std::uint32_t pair = 0; pair < 12; ++pair)
                    QCOMPARE(shared::pairSampleKey(shared::vertexSampleKey(pixel, bounce, 9u), pair),
                             shared::sampleKey(pixel, bounce, pair, 9u));
        int nets = 0;
        for (std::uint32_t key : {1u, 0x9e3779b9u, shared::sampleKey(5u, 2u, PT_PAIR_BSDF, 7u)})
            for (int k : {4, 6, 8})
                for (std::uint32_t block : {0u, 3u}) {
                    const std::uint32_t n = 1u << k;
                    for (int a = 0; a <= k; ++a) {
                        std::vector<int> cells(n, 0);
                        for (std::uint32_t i = block * n; i < (block + 1) * n; ++i) {
                            const glm::vec2 u = shared::stratified2D(i, key);
                            QVERIFY(u.x >= 0.0f && u.x < 1.0f && u.y >= 0.0f && u.y < 1.0f);
                            const std::uint32_t cx = std::uint32_t(u.x * float(1u << a)), cy = std::uint32_t(u.y * float(1u << (k - a)));
                            ++cells[cx * (1u << (k - a)) + cy];
                        }
                        for (int c : cells)
                            QCOMPARE(c, 1);
                        ++nets;
                    }
                }
        std::printf("stratified2D: %d elementary-interval partitions checked, one point in each cell\n", nets);
    }

    /// The Cornell box's ceiling beside its light, reduced to what is known exactly: a Lambert
    /// plane lit by the back face of a double-sided emissive quad hanging 0.9 units below it, at
    /// the Cornell box's coordinates (x about 500, so ray offsets are as large as there). Each
    /// pixel's direct light must match Lambert's polygon formula, E = L/2 sum_i theta_i (n . u_i),
    /// including the grazing band right beside the quad's edge where the Cycles comparison found
    /// Lucent's ceiling darker.
    void areaLightBesideSurfaceMatchesPolygonFormula()
    {
        // At 500 (the Cornell box's scale) and 5000: the ray offset grows with the coordinates.
        for (const float x0 : {500.0f, 5000.0f}) {
            const float h = 0.9f, half = 65.0f, L = 10.0f, albedo = 0.5f;
            RenderScene scene = emptyScene();
            scene.materials.push_back(lambert(glm::vec3(albedo)));
            shared::GpuMaterial light = lambert(glm::vec3(0.0f));
            light.emissive = glm::vec4(L, L, L, 0.0f);
            light.doubleSided = 1;
            scene.materials.push_back(light);
            // The plane faces +y; the quad's front faces +y too, so the plane sees its back face.
            addQuad(scene, {x0 - 400, 0, 400}, {x0 + 400, 0, 400}, {x0 + 400, 0, -400},
                    {x0 - 400, 0, -400}, 0);
            addQuad(scene, {x0 - half, h, half}, {x0 + half, h, half}, {x0 + half, h, -half},
                    {x0 - half, h, -half}, 1);
            PathTraceSettings s = testSettings();
            s.maxBounces = 0;
            // Orthographic, looking down at the band x0 + half .. x0 + half + 20 beside the quad.
            const int n = 40;
            const float ymag = 10.0f;
            const glm::vec3 centre(x0 + half + ymag, 0.0f, 0.0f);
            RenderCamera camera = lookAt(centre + glm::vec3(0, 50, 0), centre, {0, 0, -1}, 1.0f);
            camera.orthographic = true;
            camera.ymag = ymag;
            Film film = render(scene, camera, n, n, s, 512);
            const glm::vec3 corners[4] = {{x0 - half, h, half},
                                          {x0 + half, h, half},
                                          {x0 + half, h, -half},
                                          {x0 - half, h, -half}};
            auto irradiance = [&](glm::vec3 p) {
                double sum = 0.0;
                for (int i = 0; i < 4; ++i) {
                    glm::dvec3 a = glm::normalize(glm::dvec3(corners[i] - p)),
                               b = glm::normalize(glm::dvec3(corners[(i + 1) % 4] - p));
                    glm::dvec3 c = glm::cross(a, b);
                    double len = glm::length(c);
                    if (len > 0.0)
                        sum += std::atan2(len, glm::dot(a, b)) * (c.y / len);
                }
                return 0.5 * L * std::abs(sum);
            };
            double worst = 0.0, sumGot = 0.0, sumExpected = 0.0, nearGot = 0.0, nearExpected = 0.0;
            for (int y = 0; y < n; ++y)
                for (int x = 0; x < n; ++x) {
                    double expected = 0.0;
                    for (int sy = 0; sy < 4; ++sy)
                        for (int sx = 0; sx < 4; ++sx) {
                            // Camera right is +x, camera up is -z (looking down -y with up -z).
                            float px = (2.0f * (x + (sx + 0.5f) / 4) / n - 1.0f) * ymag;
                            float pz = (2.0f * (y + (sy + 0.5f) / 4) / n - 1.0f) * ymag;
                            expected +=
                                albedo / M_PI * irradiance(centre + glm::vec3(px, 0.0f, pz)) / 16.0;
                        }
                    double got = film.radiance(x, y).y;
                    worst = std::max(worst, std::abs(got - expected) / expected);
                    sumGot += got;
                    sumExpected += expected;
                    if (x < n / 8) {
                        nearGot += got;
                        nearExpected += expected;
                    }
                }
            std::printf("ceiling beside a double-sided light 0.9 below it at x %.0f: mean %.5f "
                        "(analytic %.5f), band within 2.5 "
                        "units of the edge %.4f of analytic, worst pixel off by %.2f%%\n",
                        x0, sumGot / (n * n), sumExpected / (n * n), nearGot / nearExpected,
                        100.0 * worst);
            // Measured at 1024 spp: 0.9997 / 0.9991 (x 500) and 0.992 / 0.992 (x 5000); with the
            // former offset of 1e-4 |p|: 0.954 and 0.52. At 512 spp grazing light sampling leaves
            // about 1% of noise in the mean.
            QVERIFY2(std::abs(sumGot / sumExpected - 1.0) < 0.025,
                     qPrintable(QString::number(sumGot / sumExpected)));
            QVERIFY2(std::abs(nearGot / nearExpected - 1.0) < 0.03,
                     qPrintable(QString::number(nearGot / nearExpected)));
        }
    }

    /// Out of focus, the thin lens blurs: the peak under the point light drops, its total stays.
    void thinLensBlursOutOfFocus()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(lambert(glm::vec3(0.5f)));
        addQuad(scene, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}, {-10, 0, -10}, 0);
        shared::GpuLight l{};
        l.positionType = glm::vec4(0, 0.3f, 0, float(LIGHT_POINT));
        l.colorIntensity = glm::vec4(1.0f);
        scene.lights.push_back(l);
        PathTraceSettings s = testSettings();
        s.maxBounces = 0;
        RenderCamera camera = lookAt({0, 3, 0}, {0, 0, 0}, {0, 0, -1}, 0.5f);
        const int n = 33;
        Film sharp = render(scene, camera, n, n, s, 64);
        s.apertureRadius = 0.3f;
        s.focusDistance = 1.5f;
        Film blurred = render(scene, camera, n, n, s, 64);
        double a = 0.0, b = 0.0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                a += sharp.radiance(x, y).x;
                b += blurred.radiance(x, y).x;
            }
        std::printf("thin lens: peak %.4f in focus, %.4f out of focus; sums %.2f and %.2f\n", sharp.radiance(n / 2, n / 2).x,
                    blurred.radiance(n / 2, n / 2).x, a, b);
        QVERIFY(blurred.radiance(n / 2, n / 2).x < 0.8f * sharp.radiance(n / 2, n / 2).x);
        QVERIFY(std::abs(a - b) < 0.1 * a);
    }

    /// Error against a high-sample reference falls about as 1/sqrt(spp).
    void cornellBoxConverges()
    {
        RenderScene scene;
        if (!loadRenderScene(scenePath("cornell-box/CornellBox.glb"), scene))
            QSKIP("shared Cornell box not found");
        PathTraceSettings s = testSettings();
        s.seed = 1;
        const int n = 40;
        SceneBvh bvh;
        bvh.build(scene);
        PathTraceScene pts(scene, bvh, s);
        CpuPathTracer reference(pts, cornellCamera(), n, n, s);
        for (int i = 0; i < 1024; ++i)
            reference.renderPass();
        std::vector<float> ref = reference.film().radianceImage();
        double mean = 0.0;
        for (float v : ref)
            mean += v / ref.size();
        s.seed = 2;
        CpuPathTracer tracer(pts, cornellCamera(), n, n, s);
        std::vector<double> errors;
        int spp = 0;
        for (int target : {16, 64, 256}) {
            while (spp < target) {
                tracer.renderPass();
                ++spp;
            }
            errors.push_back(rmse(tracer.film().radianceImage(), ref));
            std::printf("Cornell %dx%d: %d spp RMSE %.5f (image mean %.4f, reference 1024 spp)\n", n, n, spp, errors.back(), mean);
        }
        // Factor 4 in samples at least halves the error (independent samples: exactly 2;
        // stratified ones: more where the integrand is smooth, e.g. direct light from the
        // ceiling's quad). The reference's own noise (1024 stratified samples) is a floor under
        // the 256-spp error and shrinks the last ratio: measured 2.23 and 1.59 (independent
        // random numbers gave 1.76 and 1.95 at 3.5x the error). A biased or non-converging
        // sampler gives ratios near 1.
        double r1 = errors[0] / errors[1], r2 = errors[1] / errors[2];
        std::printf("Cornell error ratios per 4x spp: %.3f, %.3f (independent samples: 2, less with reference noise)\n", r1, r2);
        QVERIFY2(r1 > 1.8 && r1 < 3.5, qPrintable(QString::number(r1)));
        QVERIFY2(r2 > 1.3 && r2 < 3.0, qPrintable(QString::number(r2)));
        QVERIFY(mean > 0.01);
    }

    /// The same seed gives the same image on one thread and on two; another seed does not.
    void deterministicAcrossThreads()
    {
        RenderScene scene;
        if (!loadRenderScene(scenePath("cornell-box/CornellBox.glb"), scene))
            QSKIP("shared Cornell box not found");
        PathTraceSettings s;
        s.seed = 42;
        s.tileSize = 8;
        std::vector<float> images[3];
        for (int i = 0; i < 3; ++i) {
            s.threads = i == 0 ? 1 : 2;
            if (i == 2)
                s.seed = 43;
            images[i] = render(scene, cornellCamera(), 37, 29, s, 4).radianceImage();
        }
        QVERIFY(images[0] == images[1]);
        QVERIFY(images[0] != images[2]);
    }

    /// cancel() from another thread ends the pass early and leaves the film as it was; the
    /// next pass runs normally.
    void cancelLeavesFilmUnchanged()
    {
        RenderScene scene;
        if (!loadRenderScene(scenePath("cornell-box/CornellBox.glb"), scene))
            QSKIP("shared Cornell box not found");
        PathTraceSettings s;
        SceneBvh bvh;
        bvh.build(scene);
        PathTraceScene pts(scene, bvh, s);
        // About a second per pass on two cores: the cancel lands well inside it.
        CpuPathTracer tracer(pts, cornellCamera(), 1024, 1024, s);
        bool finished = true;
        std::thread worker([&] { finished = tracer.renderPass(); });
        std::this_thread::sleep_for(std::chrono::milliseconds(30));
        tracer.cancel();
        worker.join();
        QVERIFY(!finished);
        QCOMPARE(tracer.film().samples(), 0);
        for (float v : tracer.film().radianceImage())
            QCOMPARE(v, 0.0f);
        CpuPathTracer small(pts, cornellCamera(), 16, 16, s);
        small.cancel();
        QVERIFY(small.renderPass());
        QCOMPARE(small.film().samples(), 1);
    }

    /// `lucent render --method pt` end to end: linear EXR with the AOV channels, and a PNG.
    void headlessRender()
    {
        QTemporaryDir dir;
        QString exr = dir.filePath("pt.exr"), png = dir.filePath("pt.png");
        for (const QString& out : {exr, png}) {
            QProcess p;
            p.start(QStringLiteral(LUCENT_BINARY), {"render", "--method", "pt", "--backend", "cpu", "--spp", "2",
                                                     "--max-bounces", "2", "--width", "24", "--height", "16", "-o", out});
            QVERIFY(p.waitForFinished(120000));
            QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
            QVERIFY(p.readAllStandardOutput().contains("path traced 2 spp"));
        }
        auto in = OIIO::ImageInput::open(exr.toStdString());
        QVERIFY(in);
        const OIIO::ImageSpec& spec = in->spec();
        QCOMPARE(spec.width, 24);
        QCOMPARE(spec.nchannels, 10);
        QVERIFY(spec.channelindex("albedo.R") >= 0 && spec.channelindex("normal.Z") >= 0 && spec.channelindex("depth.Z") >= 0);
        std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
        QVERIFY(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
        double sum = 0.0;
        for (float v : pixels) {
            QVERIFY(std::isfinite(v));
            sum += std::abs(v);
        }
        QVERIFY(sum > 0.0);
        auto pin = OIIO::ImageInput::open(png.toStdString());
        QVERIFY(pin);
        QCOMPARE(pin->spec().height, 16);

        // --denoise: the image is the denoised one (smoother: less pixel-to-pixel variation), the
        // noisy one stays in the EXR as noisy.R/G/B.
        const QString denoised = dir.filePath("denoised.exr");
        QProcess dp;
        dp.start(QStringLiteral(LUCENT_BINARY), {"render", "--method", "pt", "--spp", "2", "--width", "48", "--height", "32",
                                                  "--denoise", "-o", denoised});
        QVERIFY(dp.waitForFinished(120000));
        QVERIFY2(dp.exitCode() == 0, dp.readAllStandardError().constData());
        QVERIFY(dp.readAllStandardOutput().contains("denoised ("));
        auto din = OIIO::ImageInput::open(denoised.toStdString());
        QVERIFY(din);
        const OIIO::ImageSpec& ds = din->spec();
        const int noisyR = ds.channelindex("noisy.R");
        QVERIFY(noisyR >= 0);
        std::vector<float> dpx(std::size_t(ds.width) * ds.height * ds.nchannels);
        QVERIFY(din->read_image(0, 0, 0, ds.nchannels, OIIO::TypeDesc::FLOAT, dpx.data()));
        auto roughness = [&](int channel) {
            double r = 0.0;
            for (int y = 0; y < ds.height; ++y)
                for (int x = 1; x < ds.width; ++x) {
                    const std::size_t i = (std::size_t(y) * ds.width + x) * ds.nchannels + channel;
                    r += std::abs(dpx[i] - dpx[i - ds.nchannels]);
                }
            return r;
        };
        std::printf("--denoise: neighbour differences %.3f (noisy %.3f)\n", roughness(0), roughness(noisyR));
        QVERIFY(roughness(0) < 0.8 * roughness(noisyR));

        QProcess bad;
        bad.start(QStringLiteral(LUCENT_BINARY), {"render", "--method", "pt", "--backend", "quantum", "-o", png});
        QVERIFY(bad.waitForFinished(60000));
        QCOMPARE(bad.exitCode(), 2);
    }

    void sharedScenesFiniteAndNonNegative_data()
    {
        QTest::addColumn<QString>("file");
        for (const char* f : {"cornell-box/CornellBox.glb", "flight-helmet/FlightHelmet.gltf", "sponza-dabrovic/sponza.gltf",
                              "fox/Fox.glb", "cesium-man/CesiumMan.glb", "iridescent-dish/IridescentDishWithOlives.glb",
                              "littlest-tokyo/LittlestTokyo.glb"})
            QTest::newRow(f) << scenePath(f);
    }

    void sharedScenesFiniteAndNonNegative()
    {
        QFETCH(QString, file);
        RenderScene scene;
        RenderCamera camera;
        if (!QFile::exists(file))
            QSKIP("shared scene not found");
        QVERIFY(loadRenderScene(file, scene, &camera));
        PathTraceSettings s;
        s.maxBounces = 6;
        Film film = render(scene, camera, 40, 30, s, 4);
        int bad = 0;
        double sum = 0.0;
        for (const std::vector<float>& image : {film.radianceImage(), film.albedoImage(), film.normalImage(), film.depthImage()})
            for (float v : image)
                if (!std::isfinite(v))
                    ++bad;
        for (float v : film.radianceImage()) {
            bad += v < 0.0f;
            sum += v;
        }
        QCOMPARE(bad, 0);
        QVERIFY2(sum > 0.0, "image is black");
    }

    /// The shared headers compile as GLSL 4.50 (the GPU backend's half of the contract).
    void sharedHeadersAreGlsl()
    {
        QString validator = QStringLiteral(LUCENT_GLSLANG);
        if (validator.isEmpty() || validator.endsWith("NOTFOUND"))
            QSKIP("glslangValidator not installed");
        QTemporaryDir dir;
        QDir(dir.path()).mkdir("shared");
        for (const char* h : {"Prelude.h", "Sampling.h", "Bsdf.h"})
            QVERIFY(QFile::copy(QStringLiteral(LUCENT_SHARED_SHADER_DIR "/") + h, dir.filePath(QString("shared/") + h)));
        std::ofstream(dir.filePath("check.comp").toStdString())
            << "#version 450 core\n#include \"shared/Bsdf.h\"\nlayout(local_size_x = 1) in;\n"
               "layout(std430, binding = 0) buffer Out { vec4 o[]; };\n"
               "void main() {\n BsdfInputs m; m.baseColor = vec3(0.8); m.metallic = 0.2; m.alpha = 0.3; m.eta = 1.5;\n"
               " m.specularColor = vec3(1); m.specularWeight = 1.0; m.transmission = 0.5;\n"
               " Rng r = rngSeed(gl_GlobalInvocationID.x, 1u, 2u, 3u); vec3 wi; float pdf;\n"
               " vec3 w = bsdfSample(m, vec3(0, 0, 1), vec3(rngNext(r), rngNext2(r)), wi, pdf);\n"
               " vec3 t, b; orthonormalBasis(wi, t, b);\n"
               " o[0] = vec4(w + t + b + sampleUniformSphere(rngNext2(r)), pdf + powerHeuristic(1.0, 2.0) + sampleTriangle(vec2(0.5)).x);\n}\n";
        gl::ShaderSource src = gl::ShaderSource::load(dir.path().toStdString(), "check.comp");
        QString flat = dir.filePath("flat.comp");
        std::ofstream(flat.toStdString()) << src.text();
        QProcess p;
        p.start(validator, {flat});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, qPrintable(QString::fromStdString(src.describeLog(p.readAllStandardOutput().toStdString()))));
    }
};

QTEST_GUILESS_MAIN(PathTracerTest)
#include "PathTracerTest.moc"
