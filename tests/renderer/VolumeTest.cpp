// KHR_materials_volume in the CPU path tracer: Beer-Lambert absorption through slabs at normal
// incidence (exact with an index-matched surface, and with the Fresnel terms of ior 1.5), nested
// volumes, a point light inside a volume (its shadow rays absorb too), thin-walled surfaces that
// neither absorb nor refract, and a thin-walled glass sphere that vanishes in a white furnace.
#include "PathTracerTestScenes.h"
#include "VolumeTestScenes.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>

using namespace lucent;
using namespace lucent::pttest;

namespace {

PathTraceSettings testSettings()
{
    PathTraceSettings s;
    s.environment = glm::vec3(0.0f);
    s.filter = PixelFilter::Box;
    s.maxBounces = 32;
    // No Russian roulette: the expectations below are matched to a fraction of a percent, and
    // at low sample counts the roulette's stratified decisions add a bias of about 0.1%.
    s.russianRouletteDepth = -1;
    return s;
}

glm::dvec3 meanRadiance(const Film& film)
{
    glm::dvec3 sum(0.0);
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x)
            sum += glm::dvec3(film.radiance(x, y));
    return sum / double(film.width() * film.height());
}

/// The mean radiance through whatever `scene` holds in front of a backdrop of radiance 1,
/// seen along -z (every ray at normal incidence on the slabs).
glm::dvec3 throughSlabs(RenderScene scene)
{
    addBackdrop(scene, 1.0f);
    return meanRadiance(render(scene, cameraAlongZ(1.0f), 16, 16, testSettings(), 256));
}

/// Per channel within `relative` of expected.
bool close(glm::dvec3 got, glm::dvec3 expected, double relative)
{
    for (int c = 0; c < 3; ++c)
        if (!(std::abs(got[c] - expected[c]) <= relative * expected[c]))
            return false;
    return true;
}

QString describe(glm::dvec3 got, glm::dvec3 expected)
{
    return QString("got (%1, %2, %3), expected (%4, %5, %6)")
        .arg(got.x, 0, 'f', 5).arg(got.y, 0, 'f', 5).arg(got.z, 0, 'f', 5)
        .arg(expected.x, 0, 'f', 5).arg(expected.y, 0, 'f', 5).arg(expected.z, 0, 'f', 5);
}

/// glTF's attenuation: attenuationColor (0.8, 0.5, 0.2) after attenuationDistance 2.
const glm::vec3 kColor(0.8f, 0.5f, 0.2f);
constexpr float kDistance = 2.0f;

/// The x centroid of the image's luminance, in world units of the orthographic view.
double centroidX(const Film& film, float halfWidth)
{
    double sum = 0.0, moment = 0.0;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const glm::vec3 c = film.radiance(x, y);
            const double l = c.x + c.y + c.z;
            sum += l;
            moment += l * ((2.0 * (x + 0.5) / film.width() - 1.0) * halfWidth);
        }
    return sum > 0.0 ? moment / sum : NAN;
}

double totalLight(const Film& film)
{
    double sum = 0.0;
    for (float v : film.radianceImage())
        sum += v;
    return sum;
}

} // namespace

class VolumeTest : public QObject
{
    Q_OBJECT
private slots:
    /// An index-matched (ior 1) slab of thickness 1 shows the backdrop times exp(-sigma * 1) =
    /// attenuationColor^(thickness / attenuationDistance), per channel, and nothing else: no
    /// Fresnel reflection, no bending.
    void indexMatchedSlabAbsorbsByBeerLambert()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(transmissive(1.0f, 0.0f, true, attenuationCoefficient(kColor, kDistance)));
        addSlab(scene, 0.0f, -1.0f, 0);
        const glm::dvec3 got = throughSlabs(scene);
        const glm::dvec3 expected = glm::pow(glm::dvec3(kColor), glm::dvec3(1.0 / kDistance));
        std::printf("ior 1 slab, thickness 1: %s\n", qPrintable(describe(got, expected)));
        QVERIFY2(close(got, expected, 0.002), qPrintable(describe(got, expected)));
    }

    /// The same slab at ior 1.5: each face passes 1 - F0 (F0 = 0.04 at normal incidence, entering
    /// and leaving alike), and the light reflected back and forth inside adds a geometric series:
    /// (1 - F0)^2 A / (1 - F0^2 A^2) with A = exp(-sigma * thickness).
    void glassSlabAbsorbsWithFresnel()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(transmissive(1.5f, 0.0f, true, attenuationCoefficient(kColor, kDistance)));
        addSlab(scene, 0.0f, -1.0f, 0);
        const glm::dvec3 got = throughSlabs(scene);
        const double f0 = 0.04;
        const glm::dvec3 a = glm::pow(glm::dvec3(kColor), glm::dvec3(1.0 / kDistance));
        const glm::dvec3 expected = (1.0 - f0) * (1.0 - f0) * a / (1.0 - f0 * f0 * a * a);
        std::printf("ior 1.5 slab, thickness 1: %s\n", qPrintable(describe(got, expected)));
        QVERIFY2(close(got, expected, 0.005), qPrintable(describe(got, expected)));
    }

    /// Without a volume (thickness 0) the same two faces are thin-walled sheets: the attenuation
    /// stored with them is ignored, each passes 1 - F0, and the light between them bounces:
    /// (1 - F0)^2 / (1 - F0^2).
    void thinWalledSheetsDoNotAbsorb()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(transmissive(1.5f, 0.0f, false, attenuationCoefficient(kColor, kDistance)));
        addSlab(scene, 0.0f, -1.0f, 0);
        const glm::dvec3 got = throughSlabs(scene);
        const double f0 = 0.04;
        const glm::dvec3 expected((1.0 - f0) * (1.0 - f0) / (1.0 - f0 * f0));
        std::printf("two thin-walled ior 1.5 sheets: %s\n", qPrintable(describe(got, expected)));
        QVERIFY2(close(got, expected, 0.005), qPrintable(describe(got, expected)));
    }

    /// A volume inside another (a 1-thick layer B in the middle of a 3-thick layer A): the path
    /// goes back into A when it leaves B, so it is absorbed by 2 units of A and 1 of B. Tracking
    /// only the current medium would give exp(-sigma_A - sigma_B).
    void nestedVolumes()
    {
        const glm::vec3 sigmaA = attenuationCoefficient(glm::vec3(0.9f, 0.7f, 0.8f), 1.0f);
        const glm::vec3 sigmaB = attenuationCoefficient(glm::vec3(0.5f, 0.9f, 0.6f), 1.0f);
        RenderScene scene = emptyScene();
        scene.materials.push_back(transmissive(1.0f, 0.0f, true, sigmaA));
        scene.materials.push_back(transmissive(1.0f, 0.0f, true, sigmaB));
        addSlab(scene, 0.0f, -3.0f, 0);
        addSlab(scene, -1.0f, -2.0f, 1);
        const glm::dvec3 got = throughSlabs(scene);
        const glm::dvec3 expected = glm::exp(-2.0 * glm::dvec3(sigmaA) - glm::dvec3(sigmaB));
        std::printf("nested ior 1 slabs: %s\n", qPrintable(describe(got, expected)));
        QVERIFY2(close(got, expected, 0.002), qPrintable(describe(got, expected)));
    }

    /// A Lambert square (albedo 0.8) and a point light 1 above it, both inside an index-matched
    /// absorbing sphere of radius 2: each pixel shows rho / pi * I cos / d^2 * exp(-sigma d) for
    /// the light's path, times exp(-sigma s) for the camera ray's s inside the sphere. The light
    /// reaches the square only by shadow rays, so this is their absorption. (The light is off to
    /// the side, out of view: seen through the sphere's narrowest lobe it would be a tiny, very
    /// bright spot.)
    void pointLightInsideVolume()
    {
        const float albedo = 0.8f, intensity = 2.0f, ymag = 0.25f, lightX = 0.6f;
        const glm::vec3 sigma = attenuationCoefficient(kColor, kDistance);
        RenderScene scene = emptyScene();
        scene.materials.push_back(transmissive(1.0f, 0.0f, true, sigma));
        scene.materials.push_back(lambert(glm::vec3(albedo)));
        addSphere(scene, glm::vec3(0.0f), 2.0f, 0);
        addQuad(scene, {-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}, 1);
        shared::GpuLight light{};
        light.positionType = glm::vec4(lightX, 0, 1, float(LIGHT_POINT));
        light.directionRange = glm::vec4(0, 0, -1, 0);
        light.colorIntensity = glm::vec4(intensity, intensity, intensity, 0);
        scene.lights.push_back(light);
        const int n = 16;
        const Film film = render(scene, cameraAlongZ(ymag), n, n, testSettings(), 32);
        glm::dvec3 expected(0.0);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                for (int sy = 0; sy < 4; ++sy)
                    for (int sx = 0; sx < 4; ++sx) {
                        const double px = (2.0 * (x + (sx + 0.5) / 4) / n - 1.0) * ymag;
                        const double py = (2.0 * (y + (sy + 0.5) / 4) / n - 1.0) * ymag;
                        const double d = std::sqrt((px - lightX) * (px - lightX) + py * py + 1.0);
                        const double s = std::sqrt(4.0 - px * px - py * py);
                        expected += albedo / M_PI * intensity / (d * d * d) * glm::exp(-glm::dvec3(sigma) * (d + s));
                    }
        expected /= double(n * n * 16);
        const glm::dvec3 got = meanRadiance(film);
        std::printf("point light inside an ior 1 volume: %s\n", qPrintable(describe(got, expected)));
        QVERIFY2(close(got, expected, 0.005), qPrintable(describe(got, expected)));
    }

    /// A thin-walled glass sphere (ior 1.5, roughness 0.1) under a uniform environment of 1
    /// vanishes: every interaction reflects F and transmits 1 - F of the light, whatever the
    /// number of bounces inside.
    void thinWalledSphereFurnace()
    {
        RenderScene scene = emptyScene();
        scene.materials.push_back(transmissive(1.5f, 0.1f, false));
        addSphere(scene, glm::vec3(0.0f), 1.0f, 0);
        PathTraceSettings s = testSettings();
        s.environment = glm::vec3(1.0f);
        s.maxBounces = 64;
        const int n = 32;
        RenderCamera camera;
        camera.view = glm::lookAt(glm::vec3(0, 0, 4), glm::vec3(0.0f), glm::vec3(0, 1, 0));
        camera.yfov = 0.6f;
        const Film film = render(scene, camera, n, n, s, 64);
        double sum = 0.0;
        int count = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const float dx = (x + 0.5f) / n - 0.5f, dy = (y + 0.5f) / n - 0.5f;
                if (dx * dx + dy * dy < 0.3f * 0.3f) { // well inside the silhouette
                    sum += film.radiance(x, y).y;
                    ++count;
                }
            }
        const double mean = sum / count;
        std::printf("thin-walled glass sphere furnace (roughness 0.1, ior 1.5, env 1): mean %.5f over %d pixels\n", mean, count);
        QVERIFY2(std::abs(mean - 1.0) < 0.01, qPrintable(QString::number(mean)));
    }

    /// A glowing stripe seen through a smooth sheet tilted by 45 degrees: thin-walled, the stripe
    /// stays where it is (only dimmed by 1 - F at 45 degrees); a 0.5-thick slab of the same glass
    /// shifts it sideways by t sin(theta - theta_t) / cos(theta_t) = 0.1645.
    void thinWalledDoesNotRefract()
    {
        const float halfHeight = 0.5f, halfWidth = 2.0f;
        const glm::vec3 n = glm::normalize(glm::vec3(1, 0, 1)), along = glm::normalize(glm::vec3(1, 0, -1)), up(0, 1, 0);
        auto stripe = [](RenderScene& scene) {
            shared::GpuMaterial m = lambert(glm::vec3(0.0f));
            m.emissive = glm::vec4(1.0f, 1.0f, 1.0f, 0.0f);
            scene.materials.push_back(m);
            addQuad(scene, {-0.1f, -1, -3}, {0.1f, -1, -3}, {0.1f, 1, -3}, {-0.1f, 1, -3}, int(scene.materials.size()) - 1);
        };
        auto sheet = [&](RenderScene& scene, glm::vec3 offset, bool facingCamera, int material) {
            const glm::vec3 a = offset - 4.0f * along - 3.0f * up, b = offset + 4.0f * along - 3.0f * up;
            const glm::vec3 c = offset + 4.0f * along + 3.0f * up, d = offset - 4.0f * along + 3.0f * up;
            if (facingCamera)
                addQuad(scene, a, b, c, d, material);
            else
                addQuad(scene, d, c, b, a, material);
        };
        auto render64 = [&](const RenderScene& scene) {
            return render(scene, cameraAlongZ(halfHeight), 64, 16, testSettings(), 16);
        };
        RenderScene bare = emptyScene();
        stripe(bare);
        const Film reference = render64(bare);

        RenderScene thin = emptyScene();
        thin.materials.push_back(transmissive(1.5f, 0.0f, false));
        sheet(thin, glm::vec3(0.0f), true, 0);
        stripe(thin);
        const Film throughThin = render64(thin);

        RenderScene thick = emptyScene();
        thick.materials.push_back(transmissive(1.5f, 0.0f, true));
        sheet(thick, glm::vec3(0.0f), true, 0);
        sheet(thick, -0.5f * n, false, 0);
        stripe(thick);
        const Film throughThick = render64(thick);

        const double c0 = centroidX(reference, halfWidth), cThin = centroidX(throughThin, halfWidth);
        const double cThick = centroidX(throughThick, halfWidth);
        const double thetaT = std::asin(std::sin(M_PI / 4) / 1.5);
        const double shift = 0.5 * std::sin(M_PI / 4 - thetaT) / std::cos(thetaT);
        // Schlick's Fresnel at 45 degrees, as the BSDF computes it.
        const double transmitted = 1.0 - (0.04 + 0.96 * std::pow(1.0 - std::cos(M_PI / 4), 5.0));
        const double ratio = totalLight(throughThin) / totalLight(reference);
        std::printf("stripe centroid: bare %.4f, through thin-walled %.4f, through a 0.5 slab %.4f (expected shift %.4f);"
                    " thin-walled passes %.4f (1 - F = %.4f)\n",
                    c0, cThin, cThick, shift, ratio, transmitted);
        QVERIFY2(std::abs(c0) < 1e-3, qPrintable(QString::number(c0)));
        QVERIFY2(std::abs(cThin - c0) < 0.005, qPrintable(QString::number(cThin)));
        QVERIFY2(std::abs(cThick - shift) < 0.01, qPrintable(QString::number(cThick)));
        QVERIFY2(std::abs(ratio - transmitted) < 0.01, qPrintable(QString::number(ratio)));
    }
};

QTEST_GUILESS_MAIN(VolumeTest)
#include "VolumeTest.moc"
