// The importance-sampled HDR environment (EnvironmentMap and shaders/shared/EnvironmentSampling.h):
// the pdf integrates to 1, sample() and pdf() agree, samples follow the pdf (chi-square over
// sub-texel bins) and the pdf follows radiance x solid angle, a bright texel draws the samples,
// the direction convention is Blender's, files load (EXR, HDR) and bad ones give errors, the
// shared functions compiled as GLSL (llvmpipe in CI) give what the C++ side gives, and the CPU
// path tracer lit by a map gives a Lambert plane's analytic radiance. (The GPU backend against the
// CPU one under a map: test_gpu_path_tracer.)
#include "PathTracerTestScenes.h"

#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "gl/Buffer.h"
#include "gl/Program.h"
#include "pathtrace/EnvironmentMap.h"
#include "pathtrace/PathTraceScene.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>

using namespace lucent;
using namespace lucent::pttest;

namespace {

EnvironmentMap makeMap(int w, int h, const std::function<glm::vec3(int, int)>& texel)
{
    std::vector<float> rgb;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            glm::vec3 c = texel(i, j);
            rgb.insert(rgb.end(), {c.x, c.y, c.z});
        }
    std::string error;
    auto map = EnvironmentMap::fromTexels(w, h, std::move(rgb), error);
    if (!map)
        qFatal("%s", error.c_str());
    return *map;
}

/// A smooth sky with a warm blob, a dark band and a hot spot: every feature the sampler meets.
EnvironmentMap skyMap(int w, int h)
{
    return makeMap(w, h, [&](int i, int j) {
        float u = (i + 0.5f) / w, v = (j + 0.5f) / h;
        float sky = 0.3f + 0.7f * std::cos(v * 1.5f) * (1.0f + 0.5f * std::sin(6.2831853f * u * 2.0f));
        glm::vec3 c = glm::vec3(0.5f, 0.7f, 1.0f) * std::max(sky, 0.0f);
        if (j == h / 2)
            c = glm::vec3(0.0f); // a row without light
        if (i == w / 3 && j == h / 4)
            c += glm::vec3(200.0f, 180.0f, 150.0f);
        return c;
    });
}

/// The unit world direction at map coordinates (u, v).
glm::vec3 directionAt(const EnvironmentMap& map, double u, double v)
{
    double theta = M_PI * v, phi = 2.0 * M_PI * (u - 0.5);
    glm::vec3 m(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)), float(std::sin(theta) * std::sin(phi)));
    return shared::envFromMap(map.params(), m);
}

/// Integral over the sphere of f(direction) by the midpoint rule in (u, v), k x k points per
/// texel (so the grid follows the texel boundaries): d omega = 2 pi^2 sin(theta) du dv.
double integrate(const EnvironmentMap& map, int k, const std::function<double(const glm::vec3&)>& f)
{
    const int nu = map.width() * k, nv = map.height() * k;
    double sum = 0.0;
    for (int b = 0; b < nv; ++b) {
        double v = (b + 0.5) / nv;
        double row = 0.0;
        for (int a = 0; a < nu; ++a)
            row += f(directionAt(map, (a + 0.5) / nu, v));
        sum += row * std::sin(M_PI * v);
    }
    return sum * (2.0 * M_PI / nu) * (M_PI / nv);
}

/// Map coordinates of a world direction, as the lookup computes them.
glm::vec2 uvOf(const EnvironmentMap& map, const glm::vec3& d)
{
    return shared::envMapUv(shared::envToMap(map.params(), d));
}

/// A white-ish Lambert floor (albedo 0.8, 200 units wide) at y = 0 facing up, seen from 5 above
/// with a narrow field: every pixel sees the floor near the origin, and the floor sees the
/// whole upper hemisphere of the environment and nothing else.
struct FloorScene
{
    RenderScene scene = emptyScene();
    RenderCamera camera;
    FloorScene()
    {
        scene.materials.push_back(lambert(glm::vec3(0.8f)));
        addQuad(scene, {-100, 0, 100}, {100, 0, 100}, {100, 0, -100}, {-100, 0, -100}, 0);
        camera.view = glm::lookAt(glm::vec3(0, 5, 0), glm::vec3(0), glm::vec3(0, 0, -1));
        camera.yfov = 0.3f;
    }
};

/// Per channel, the image mean and its standard error (pixels are independent samples).
void meanAndError(const std::vector<float>& image, glm::dvec3& mean, glm::dvec3& error)
{
    const std::size_t n = image.size() / 3;
    glm::dvec3 sum(0.0), sum2(0.0);
    for (std::size_t p = 0; p < n; ++p)
        for (int c = 0; c < 3; ++c) {
            sum[c] += image[p * 3 + c];
            sum2[c] += double(image[p * 3 + c]) * image[p * 3 + c];
        }
    mean = sum / double(n);
    error = glm::sqrt(glm::max(sum2 / double(n) - mean * mean, glm::dvec3(0.0)) / double(n - 1));
}

/// The radiance channels of a `lucent render` EXR (R, G, B first).
std::vector<float> readRadiance(const QString& path)
{
    auto in = OIIO::ImageInput::open(path.toStdString());
    if (!in)
        return {};
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> rgb(std::size_t(spec.width) * spec.height * 3);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb.data()))
        return {};
    return rgb;
}

bool writeImage(const std::string& path, int w, int h, int channels, const std::vector<float>& data)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        return false;
    OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::FLOAT);
    bool ok = out->open(path, spec) && out->write_image(OIIO::TypeDesc::FLOAT, data.data());
    return out->close() && ok;
}

} // namespace

class EnvironmentMapTest : public QObject
{
    Q_OBJECT

private slots:
    void pdfIntegratesToOne_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("constant") << 0;
        QTest::newRow("sky 32x16") << 1;
        QTest::newRow("sky 37x19 rotated") << 2;
        QTest::newRow("one texel") << 3;
    }

    void pdfIntegratesToOne()
    {
        QFETCH(int, kind);
        EnvironmentMap map = kind == 0 ? EnvironmentMap::constant(glm::vec3(0.4f))
                             : kind == 1 ? skyMap(32, 16)
                             : kind == 2 ? skyMap(37, 19)
                                         : makeMap(16, 8, [](int i, int j) { return glm::vec3(i == 11 && j == 2 ? 50.0f : 0.0f); });
        if (kind == 2)
            map.setRotation(0.7f);
        const double total = integrate(map, kind == 0 ? 512 : 8, [&](const glm::vec3& d) { return map.pdf(d); });
        std::printf("  integral of the pdf over the sphere: %.6f\n", total);
        QVERIFY2(std::abs(total - 1.0) < 1e-3, qPrintable(QString::number(total, 'g', 8)));
        if (kind == 0)
            QCOMPARE(map.pdf(glm::vec3(0, 1, 0)), map.pdf(glm::normalize(glm::vec3(1, -2, 3))));
    }

    /// The pdf sample() returns is pdf(direction) and the radiance is radiance(direction), but where
    /// float rounding puts a direction on a texel edge into the neighbour.
    void sampleAndPdfAgree()
    {
        EnvironmentMap map = skyMap(37, 19);
        map.setRotation(-2.0f);
        map.setStrength(3.0f);
        std::mt19937 gen(5);
        std::uniform_real_distribution<float> uni(0.0f, 1.0f);
        int mismatches = 0, onEdge = 0, zero = 0;
        const int n = 200000;
        for (int s = 0; s < n; ++s) {
            glm::vec2 u(std::min(uni(gen), 0.99999994f), std::min(uni(gen), 0.99999994f));
            EnvironmentMap::Sample smp = map.sample(u);
            QVERIFY(std::abs(glm::length(smp.direction) - 1.0f) < 1e-5f);
            if (!(smp.pdf > 0.0f)) {
                ++zero;
                continue;
            }
            float p = map.pdf(smp.direction);
            glm::vec3 l = map.radiance(smp.direction);
            bool same = std::abs(p - smp.pdf) <= 1e-5f * smp.pdf && glm::all(glm::lessThanEqual(glm::abs(l - smp.radiance), 1e-5f * (l + 1e-6f)));
            if (same)
                continue;
            glm::vec2 uv = uvOf(map, smp.direction);
            float fx = uv.x * map.width() - std::round(uv.x * map.width());
            float fy = uv.y * map.height() - std::round(uv.y * map.height());
            if (std::abs(fx) < 1e-4f || std::abs(fy) < 1e-4f)
                ++onEdge;
            else
                ++mismatches;
        }
        std::printf("  %d samples: %d disagree off texel edges, %d on an edge, %d with pdf 0\n", n, mismatches, onEdge, zero);
        QCOMPARE(mismatches, 0);
        QCOMPARE(zero, 0);
        QVERIFY(onEdge <= n / 1000);
    }

    /// Samples against the pdf: each texel split into 2 x 2 bins of equal solid angle (halves in
    /// phi and in cos theta), expected count = N * pdf * solid angle / 4.
    void samplesFollowThePdf()
    {
        const EnvironmentMap map = skyMap(8, 4);
        const int w = map.width(), h = map.height();
        std::vector<double> expected(std::size_t(w) * h * 4), count(expected.size(), 0.0);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                double p = map.pdf(directionAt(map, (i + 0.5) / w, (j + 0.5) / h)) * shared::envTexelSolidAngle(map.params(), j);
                for (int q = 0; q < 4; ++q)
                    expected[(std::size_t(j) * w + i) * 4 + q] = p / 4.0;
            }
        std::mt19937 gen(17);
        std::uniform_real_distribution<float> uni(0.0f, 1.0f);
        const int n = 400000;
        for (int s = 0; s < n; ++s) {
            EnvironmentMap::Sample smp = map.sample({std::min(uni(gen), 0.99999994f), std::min(uni(gen), 0.99999994f)});
            glm::vec3 m = shared::envToMap(map.params(), smp.direction);
            glm::vec2 uv = shared::envMapUv(m);
            int i = std::min(int(uv.x * w), w - 1), j = std::min(int(uv.y * h), h - 1);
            double z0 = std::cos(M_PI * j / h), z1 = std::cos(M_PI * (j + 1) / h);
            int q = (uv.x * w - i >= 0.5f ? 1 : 0) + (m.y < 0.5 * (z0 + z1) ? 2 : 0);
            count[(std::size_t(j) * w + i) * 4 + q] += 1.0;
        }
        double chi2 = 0.0;
        int bins = 0;
        for (std::size_t b = 0; b < count.size(); ++b) {
            double e = expected[b] * n;
            if (e <= 0.0) {
                QCOMPARE(count[b], 0.0);
                continue;
            }
            chi2 += (count[b] - e) * (count[b] - e) / e;
            ++bins;
        }
        // Degrees of freedom bins - 1: mean that, standard deviation sqrt(2 (bins - 1)).
        const double dof = bins - 1, limit = dof + 5.0 * std::sqrt(2.0 * dof);
        std::printf("  chi-square %.1f over %d bins (limit %.1f)\n", chi2, bins, limit);
        QVERIFY2(chi2 < limit, qPrintable(QString::number(chi2)));
    }

    /// Per texel, the probability the sampler gives it against its share of the luminance the
    /// lookup returns, integrated over solid angle: the distribution follows radiance x solid
    /// angle (the solid angle alone misses it by far, as the second comparison shows).
    void pdfFollowsRadianceTimesSolidAngle()
    {
        EnvironmentMap map = makeMap(32, 16, [](int i, int j) {
            float u = (i + 0.5f) / 32.0f, v = (j + 0.5f) / 16.0f;
            return glm::vec3(0.2f + std::pow(std::sin(3.14159f * v), 2.0f) * (1.0f + 0.8f * std::cos(6.2831853f * u)),
                             0.5f, 0.1f + v);
        });
        const int w = map.width(), h = map.height(), k = 8;
        const double total = integrate(map, k, [&](const glm::vec3& d) { return shared::luminance(map.radiance(d)); });
        double worst = 0.0, worstUniform = 0.0;
        for (int j = 0; j < h; ++j) {
            const double omega = shared::envTexelSolidAngle(map.params(), j);
            for (int i = 0; i < w; ++i) {
                double lum = 0.0;
                for (int b = 0; b < k; ++b) {
                    double v = (j + (b + 0.5) / k) / h;
                    for (int a = 0; a < k; ++a)
                        lum += shared::luminance(map.radiance(directionAt(map, (i + (a + 0.5) / k) / w, v))) * std::sin(M_PI * v);
                }
                const double share = lum * (2.0 * M_PI / (w * k)) * (M_PI / (h * k)) / total;
                const double p = map.pdf(directionAt(map, (i + 0.5) / w, (j + 0.5) / h)) * omega;
                worst = std::max(worst, std::abs(p / share - 1.0));
                worstUniform = std::max(worstUniform, std::abs(omega / (4.0 * M_PI) / share - 1.0));
            }
        }
        std::printf("  texel probability against its radiance share: worst relative difference %.4f "
                    "(solid angle alone: %.3f)\n", worst, worstUniform);
        QVERIFY2(worst < 0.02, qPrintable(QString::number(worst)));
        QVERIFY(worstUniform > 0.3);
    }

    /// One texel 1e5 times brighter than the rest: the bilinear lookup spreads its light over
    /// its 3 x 3 neighbourhood (36/64 of it inside the texel), and the samples go there.
    void brightTexelDrawsTheSamples()
    {
        const int w = 32, h = 16, bi = 20, bj = 5;
        const EnvironmentMap map = makeMap(w, h, [&](int i, int j) { return glm::vec3(i == bi && j == bj ? 1000.0f : 0.01f); });
        std::mt19937 gen(3);
        std::uniform_real_distribution<float> uni(0.0f, 1.0f);
        const int n = 100000;
        int inside = 0, around = 0;
        for (int s = 0; s < n; ++s) {
            EnvironmentMap::Sample smp = map.sample({std::min(uni(gen), 0.99999994f), std::min(uni(gen), 0.99999994f)});
            glm::vec2 uv = uvOf(map, smp.direction);
            int i = std::min(int(uv.x * w), w - 1), j = std::min(int(uv.y * h), h - 1);
            inside += i == bi && j == bj;
            around += std::abs(i - bi) <= 1 && std::abs(j - bj) <= 1;
        }
        // The spike's light against the background's (1e-2 over the sphere, as luminance).
        const double spike = 1000.0 * shared::envTexelSolidAngle(map.params(), bj);
        const double share = spike / (spike + 0.01 * 4.0 * M_PI);
        std::printf("  bright texel: %.4f of the samples inside it (expected %.4f), %.4f within one texel "
                    "(expected > %.4f); uniform would give %.4f\n",
                    double(inside) / n, share * 36.0 / 64.0, double(around) / n, share,
                    shared::envTexelSolidAngle(map.params(), bj) / (4.0 * M_PI));
        QVERIFY(std::abs(double(inside) / n - share * 36.0 / 64.0) < 0.01);
        QVERIFY(double(around) / n > share - 0.005);
    }

    /// Blender's equirectangular convention after the glTF axis change: the image centre looks
    /// along +X, u = 0.75 along +Z, the top row is +Y; a rotation a reads the map at R_y(a) d.
    void directionConvention()
    {
        // Two texels side by side: centres at u = 0.25 (-Z) and u = 0.75 (+Z), on the horizon.
        EnvironmentMap lr = makeMap(2, 1, [](int i, int) { return i == 0 ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1); });
        auto near = [](glm::vec3 a, glm::vec3 b) { return glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(1e-5f))); };
        QVERIFY(near(lr.radiance({0, 0, 1}), {0, 0, 1}));
        QVERIFY(near(lr.radiance({0, 0, -1}), {1, 0, 0}));
        QVERIFY(near(lr.radiance({1, 0, 0}), {0.5f, 0, 0.5f}));
        QVERIFY(near(lr.radiance({-1, 0, 0}), {0.5f, 0, 0.5f}));
        // Blender's Mapping rotation Z = 90 degrees turns Blender's +X into +Y, glTF's -Z.
        lr.setRotation(float(M_PI / 2));
        QVERIFY(near(lr.radiance({1, 0, 0}), {1, 0, 0}));
        QVERIFY(near(lr.radiance({-1, 0, 0}), {0, 0, 1}));
        // Two rows: the top one is the sky.
        const EnvironmentMap tb = makeMap(1, 2, [](int, int j) { return j == 0 ? glm::vec3(2.0f) : glm::vec3(0.5f); });
        QVERIFY(near(tb.radiance({0, 1, 0}), glm::vec3(2.0f)));
        QVERIFY(near(tb.radiance({0, -1, 0}), glm::vec3(0.5f)));
        QVERIFY(near(tb.radiance(glm::normalize(glm::vec3(1, 0, 1))), glm::vec3(1.25f)));
    }

    void constantAndBlackMaps()
    {
        EnvironmentMap c = EnvironmentMap::constant(glm::vec3(0.25f, 0.5f, 1.0f));
        QVERIFY(c.isConstant());
        QVERIFY(!c.isBlack());
        c.setStrength(2.0f);
        QCOMPARE(c.constantRadiance(), glm::vec3(0.5f, 1.0f, 2.0f));
        QCOMPARE(c.radiance(glm::normalize(glm::vec3(0.3f, -0.2f, 0.9f))), glm::vec3(0.5f, 1.0f, 2.0f));
        QVERIFY(std::abs(c.pdf(glm::vec3(0, 0, 1)) * 4.0 * M_PI - 1.0) < 1e-5);
        QVERIFY(glm::all(glm::lessThan(glm::abs(c.meanRadiance() - glm::vec3(0.5f, 1.0f, 2.0f)), glm::vec3(1e-6f))));
        // Half the sphere at 2, half at 0: the mean is 1.
        const EnvironmentMap half = makeMap(8, 4, [](int, int j) { return glm::vec3(j < 2 ? 2.0f : 0.0f); });
        QVERIFY(std::abs(half.meanRadiance().y - 1.0f) < 1e-5f);
        QVERIFY(makeMap(6, 3, [](int, int) { return glm::vec3(0.7f); }).isConstant());
        QVERIFY(!skyMap(6, 3).isConstant());

        const EnvironmentMap black = makeMap(8, 4, [](int, int) { return glm::vec3(0.0f); });
        QVERIFY(black.isBlack());
        QCOMPARE(black.pdf(glm::vec3(0, 1, 0)), 0.0f);
        QCOMPARE(black.sample({0.3f, 0.6f}).pdf, 0.0f);
        QCOMPARE(black.sample({0.3f, 0.6f}).radiance, glm::vec3(0.0f));
    }

    /// Texels that are not light (NaN, infinite, negative) become 0 and are never sampled.
    void badTexelsBecomeZero()
    {
        const float nan = std::nanf(""), inf = INFINITY;
        const EnvironmentMap map = makeMap(4, 2, [&](int i, int j) {
            if (j == 0)
                return i == 0 ? glm::vec3(nan, 1, 1) : i == 1 ? glm::vec3(inf) : i == 2 ? glm::vec3(-5.0f) : glm::vec3(1.0f);
            return glm::vec3(1.0f);
        });
        QVERIFY(!map.isBlack());
        std::mt19937 gen(2);
        std::uniform_real_distribution<float> uni(0.0f, 0.99999994f);
        for (int s = 0; s < 5000; ++s) {
            EnvironmentMap::Sample smp = map.sample({uni(gen), uni(gen)});
            QVERIFY(std::isfinite(smp.pdf) && smp.pdf > 0.0f);
            QVERIFY(std::isfinite(smp.radiance.x + smp.radiance.y + smp.radiance.z));
            QVERIFY(glm::all(glm::greaterThanEqual(smp.radiance, glm::vec3(0.0f))));
        }
        for (int k = 0; k < 9; ++k)
            QCOMPARE(map.table()[k], k < 3 ? (k == 0 ? 0.0f : 1.0f) : 0.0f);
        std::string error;
        QVERIFY(!EnvironmentMap::fromTexels(0, 4, {}, error));
        QVERIFY(!EnvironmentMap::fromTexels(70000, 1, std::vector<float>(210000), error));
        QVERIFY(!EnvironmentMap::fromTexels(4, 2, std::vector<float>(5), error));
        QVERIFY(!error.empty());
    }

    /// EXR and Radiance HDR files through OpenImageIO: texels as written, top row first.
    void loadsExrAndHdr()
    {
        QTemporaryDir dir;
        const int w = 8, h = 4;
        std::vector<float> rgb(std::size_t(w) * h * 3);
        for (std::size_t k = 0; k < rgb.size(); ++k)
            rgb[k] = 0.125f * float(k % 17) + 0.5f;
        rgb[0] = 40.0f; // top-left texel: u = 0 (-X), the top row
        for (const char* name : {"env.exr", "env.hdr"}) {
            const std::string path = dir.filePath(name).toStdString();
            QVERIFY(writeImage(path, w, h, 3, rgb));
            std::string error;
            auto map = EnvironmentMap::load(path, error);
            QVERIFY2(map, error.c_str());
            QCOMPARE(map->width(), w);
            QCOMPARE(map->height(), h);
            const bool exact = std::string(name) == "env.exr";
            // RGBE keeps 8 bits of mantissa under the texel's largest channel's exponent.
            auto texelMax = [&](std::size_t k) { return std::max({rgb[k / 3 * 3], rgb[k / 3 * 3 + 1], rgb[k / 3 * 3 + 2]}); };
            for (std::size_t k = 0; k < rgb.size(); ++k)
                QVERIFY2(exact ? map->table()[k] == rgb[k] : std::abs(map->table()[k] - rgb[k]) <= texelMax(k) / 128.0f,
                         qPrintable(QString("%1: %2 vs %3").arg(k).arg(map->table()[k]).arg(rgb[k])));
        }
        // One channel: grey.
        const std::string grey = dir.filePath("grey.exr").toStdString();
        QVERIFY(writeImage(grey, 2, 2, 1, {1.0f, 2.0f, 3.0f, 4.0f}));
        std::string error;
        auto g = EnvironmentMap::load(grey, error);
        QVERIFY2(g, error.c_str());
        QCOMPARE(g->table()[9], 4.0f);
        QCOMPARE(g->table()[11], 4.0f);
    }

    void badFilesGiveErrors()
    {
        QTemporaryDir dir;
        std::string error;
        QVERIFY(!EnvironmentMap::load(dir.filePath("missing.hdr").toStdString(), error));
        std::printf("  missing: %s\n", error.c_str());
        QVERIFY(error.find("no such file") != std::string::npos);

        error.clear();
        QVERIFY(!EnvironmentMap::load(dir.path().toStdString(), error));
        std::printf("  directory: %s\n", error.c_str());
        QVERIFY(!error.empty());

        const std::string text = dir.filePath("text.hdr").toStdString();
        std::ofstream(text) << "this is not an image\n";
        error.clear();
        QVERIFY(!EnvironmentMap::load(text, error));
        std::printf("  text: %s\n", error.c_str());
        QVERIFY(!error.empty());

        // A Radiance header that claims 100000 x 100000 texels over a few bytes of data.
        const std::string huge = dir.filePath("huge.hdr").toStdString();
        std::ofstream(huge, std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n" << std::string(64, '\x80');
        error.clear();
        QVERIFY(!EnvironmentMap::load(huge, error));
        std::printf("  huge: %s\n", error.c_str());
        QVERIFY(!error.empty());

        // A valid EXR cut in half.
        const std::string cut = dir.filePath("cut.exr").toStdString();
        std::vector<float> rgb(64 * 32 * 3, 1.0f);
        for (std::size_t k = 0; k < rgb.size(); ++k)
            rgb[k] = float(k % 101) * 0.37f; // not constant: no trivially compressed file
        QVERIFY(writeImage(cut, 64, 32, 3, rgb));
        QFile f(QString::fromStdString(cut));
        QVERIFY(f.open(QIODevice::ReadWrite));
        QVERIFY(f.resize(f.size() / 2));
        f.close();
        error.clear();
        QVERIFY(!EnvironmentMap::load(cut, error));
        std::printf("  truncated: %s\n", error.c_str());
        QVERIFY(!error.empty());

        // NaN, infinite and negative texels in a file load as 0.
        const std::string odd = dir.filePath("odd.exr").toStdString();
        QVERIFY(writeImage(odd, 2, 1, 3, {std::nanf(""), -1.0f, INFINITY, 0.5f, 0.5f, 0.5f}));
        error.clear();
        auto map = EnvironmentMap::load(odd, error);
        QVERIFY2(map, error.c_str());
        QCOMPARE(map->table()[0], 0.0f);
        QCOMPARE(map->table()[1], 0.0f);
        QCOMPARE(map->table()[2], 0.0f);
        QCOMPARE(map->table()[3], 0.5f);
    }

    /// A Lambert plane facing up under light from above only: rows down to the first one below
    /// the horizon hold L (so the bilinear lookup is L over the whole upper hemisphere), the rest
    /// 0. Irradiance pi L, outgoing radiance albedo x L x strength, exactly.
    void lambertPlaneUnderUpperHemisphere()
    {
        const glm::vec3 sky(1.0f, 0.6f, 0.3f);
        auto map = std::make_shared<EnvironmentMap>(makeMap(64, 32, [&](int, int j) { return j <= 16 ? sky : glm::vec3(0.0f); }));
        map->setStrength(1.5f);
        map->setRotation(0.4f);
        QVERIFY(!map->isConstant());
        FloorScene f;
        PathTraceSettings s;
        s.environmentMap = map;
        s.maxBounces = 2;
        s.seed = 4;
        const Film film = render(f.scene, f.camera, 32, 32, s, 32);
        glm::dvec3 mean, error;
        meanAndError(film.radianceImage(), mean, error);
        const glm::dvec3 expected = glm::dvec3(0.8 * 1.5) * glm::dvec3(sky);
        std::printf("  plane under an upper-hemisphere map: %.5f %.5f %.5f (expected %.5f %.5f %.5f, standard error %.5f)\n",
                    mean.x, mean.y, mean.z, expected.x, expected.y, expected.z, error.x);
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(mean[c] - expected[c]) < 4.0 * error[c] + 1e-4 * expected[c],
                     qPrintable(QString("channel %1: %2 vs %3").arg(c).arg(mean[c]).arg(expected[c])));
    }

    /// The same plane under a sky with a sun-like spot and a dark ground, rotated: the radiance is
    /// albedo / pi x the integral of L cos over the upper hemisphere (quadrature of the lookup).
    /// Importance sampling shows in the noise: against cosine sampling alone (the Lambert BSDF's
    /// strategy, whose variance the same quadrature gives) the pixels are far less noisy.
    void lambertPlaneUnderSkyWithSun()
    {
        auto map = std::make_shared<EnvironmentMap>(makeMap(64, 32, [](int i, int j) {
            float v = (j + 0.5f) / 32.0f, u = (i + 0.5f) / 64.0f;
            glm::vec3 c = j < 16 ? glm::vec3(0.3f, 0.5f, 0.9f) * (1.2f - v) * (1.0f + 0.3f * std::cos(6.2831853f * u))
                                 : glm::vec3(0.05f, 0.04f, 0.03f);
            if ((i == 40 || i == 41) && (j == 9 || j == 10))
                c += glm::vec3(400.0f, 380.0f, 350.0f);
            return c;
        }));
        map->setRotation(-1.3f);
        const EnvironmentMap& m = *map;
        glm::dvec3 integral(0.0), square(0.0);
        const int k = 16, nu = m.width() * k, nv = m.height() * k;
        for (int b = 0; b < nv / 2; ++b) { // the upper half: v < 0.5
            const double v = (b + 0.5) / nv;
            for (int a = 0; a < nu; ++a) {
                const glm::vec3 d = directionAt(m, (a + 0.5) / nu, v);
                const glm::dvec3 l(m.radiance(d));
                integral += l * double(d.y) * std::sin(M_PI * v);
                square += l * l * double(d.y) * std::sin(M_PI * v);
            }
        }
        integral *= (2.0 * M_PI / nu) * (M_PI / nv);
        square *= (2.0 * M_PI / nu) * (M_PI / nv);
        const glm::dvec3 expected = 0.8 * integral / M_PI;
        // One cosine-sampled estimate is 0.8 L: its variance is E[(0.8 L)^2] - expected^2.
        const double cosineDeviation = std::sqrt(0.64 * square.y / M_PI - expected.y * expected.y);
        FloorScene f;
        PathTraceSettings s;
        s.environmentMap = map;
        s.maxBounces = 2;
        s.seed = 8;
        const Film film = render(f.scene, f.camera, 32, 32, s, 32);
        glm::dvec3 mean, error;
        meanAndError(film.radianceImage(), mean, error);
        std::printf("  plane under a sky with a sun: %.5f %.5f %.5f (expected %.5f %.5f %.5f), standard error %.5f %.5f %.5f\n",
                    mean.x, mean.y, mean.z, expected.x, expected.y, expected.z, error.x, error.y, error.z);
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(mean[c] - expected[c]) < 4.0 * error[c] + 1e-3 * expected[c],
                     qPrintable(QString("channel %1: %2 vs %3").arg(c).arg(mean[c]).arg(expected[c])));
        const double pixelDeviation = error.y * std::sqrt(32.0 * 32.0);
        const double cosinePixel = cosineDeviation / std::sqrt(32.0);
        std::printf("  standard deviation of a 32 spp pixel (green): %.4f; cosine sampling alone: %.4f (%.1fx the variance)\n",
                    pixelDeviation, cosinePixel, cosinePixel * cosinePixel / (pixelDeviation * pixelDeviation));
        QVERIFY(pixelDeviation * 3.0 < cosinePixel);
    }

    /// A uniform image is the constant environment: the same image as the colour, bit for bit.
    void uniformMapIsTheConstantEnvironment()
    {
        FloorScene f;
        f.scene.materials[0] = plainMaterial(glm::vec3(0.6f, 0.5f, 0.4f), 0.0f, 0.5f);
        PathTraceSettings colour;
        colour.environment = glm::vec3(0.7f, 0.8f, 0.9f);
        colour.maxBounces = 2;
        PathTraceSettings image = colour;
        image.environment.reset();
        auto map = std::make_shared<EnvironmentMap>(makeMap(16, 8, [](int, int) { return glm::vec3(0.35f, 0.4f, 0.45f); }));
        map->setStrength(2.0f);
        image.environmentMap = map;
        QVERIFY(render(f.scene, f.camera, 16, 16, colour, 4).radianceImage() == render(f.scene, f.camera, 16, 16, image, 4).radianceImage());
    }

    /// `lucent render --method pt --environment FILE` end to end: a uniform 0.5 map at strength
    /// 2 renders exactly what --environment 1 does (the constant path), and a sky map rotated
    /// and scaled renders on both backends.
    void headlessRenderWithAMap()
    {
        QTemporaryDir dir;
        const QString uniform = dir.filePath("uniform.exr"), sky = dir.filePath("sky.hdr");
        QVERIFY(writeImage(uniform.toStdString(), 8, 4, 3, std::vector<float>(8 * 4 * 3, 0.5f)));
        std::vector<float> rgb;
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 32; ++i)
                for (int c = 0; c < 3; ++c)
                    rgb.push_back(j < 8 ? 0.2f + 0.1f * c + (i == 5 && j == 3 ? 80.0f : 0.0f) : 0.03f);
        QVERIFY(writeImage(sky.toStdString(), 32, 16, 3, rgb));
        auto render = [&](const QStringList& extra, const QString& out) {
            QProcess p;
            p.start(QStringLiteral(LUCENT_BINARY), QStringList{"render", "--method", "pt", "--spp", "2", "--max-bounces", "2",
                                                              "--width", "24", "--height", "16", "-o", out} + extra);
            if (!p.waitForFinished(120000) || p.exitCode() != 0) {
                qWarning("%s", p.readAllStandardError().constData());
                return std::vector<float>();
            }
            return readRadiance(out);
        };
        const std::vector<float> colour = render({"--environment", "1"}, dir.filePath("colour.exr"));
        const std::vector<float> image = render({"--environment", uniform, "--environment-strength", "2"}, dir.filePath("image.exr"));
        QVERIFY(!colour.empty());
        QVERIFY(colour == image);
        for (const char* backend : {"cpu", "gpu"}) {
            const std::vector<float> lit = render({"--environment", sky, "--environment-strength", "1.5", "--environment-rotation",
                                                   "90", "--backend", backend},
                                                  dir.filePath(QString("sky-%1.exr").arg(backend)));
            QVERIFY2(!lit.empty(), backend);
            double sum = 0.0;
            for (float v : lit) {
                QVERIFY(std::isfinite(v) && v >= 0.0f);
                sum += v;
            }
            QVERIFY(sum > 0.0);
        }
    }

    /// The shared functions compiled as GLSL 4.50 and run (llvmpipe in CI) against the C++ ones:
    /// the same directions, radiance and pdfs from the same numbers, and the same lookups.
    void glslMatchesCpp()
    {
        std::unique_ptr<EglContext> context;
        try {
            context = std::make_unique<EglContext>();
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        EnvironmentMap map = skyMap(37, 19);
        map.setRotation(1.1f);
        map.setStrength(0.8f);
        QTemporaryDir dir;
        std::ofstream(dir.filePath("env_check.comp").toStdString())
            << "#version 450 core\nlayout(local_size_x = 64) in;\n"
               "layout(std430, binding = 0) readonly buffer Table { float table[]; };\n"
               "layout(std430, binding = 1) readonly buffer In { vec4 inputs[]; };\n"
               "layout(std430, binding = 2) buffer Out { vec4 outputs[]; };\n"
               "uniform int width; uniform int height; uniform float strength; uniform vec2 rotation; uniform int count;\n"
               "#define ENV_AT(i) table[(i)]\n"
               "#include \"" LUCENT_SHARED_SHADER_DIR "/EnvironmentSampling.h\"\n"
               "void main() {\n"
               " uint k = gl_GlobalInvocationID.x; if (k >= uint(count)) return;\n"
               " EnvironmentParams e; e.width = width; e.height = height; e.strength = strength;\n"
               " e.cosRotation = rotation.x; e.sinRotation = rotation.y;\n"
               " vec3 d, l; float p = envSample(e, inputs[k].xy, d, l);\n"
               " vec3 q = normalize(vec3(inputs[k].z, inputs[k].w, inputs[k].x - 0.5));\n"
               " outputs[4u * k] = vec4(d, p); outputs[4u * k + 1u] = vec4(l, 0.0);\n"
               " outputs[4u * k + 2u] = vec4(envRadiance(e, q), envPdf(e, q)); outputs[4u * k + 3u] = vec4(envMapUv(envToMap(e, q)), 0, 0);\n"
               "}\n";
        gl::Program program = gl::Program::compute(dir.path().toStdString(), "env_check.comp");
        const int n = 4096;
        std::mt19937 gen(23);
        std::uniform_real_distribution<float> uni(0.0f, 0.99999994f), sym(-1.0f, 1.0f);
        std::vector<glm::vec4> inputs(n);
        for (glm::vec4& in : inputs)
            in = glm::vec4(uni(gen), uni(gen), sym(gen), sym(gen));
        gl::Buffer table, in, out;
        table.upload(map.table());
        in.upload(inputs);
        out.upload(std::vector<glm::vec4>(std::size_t(n) * 4));
        table.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
        in.bindBase(GL_SHADER_STORAGE_BUFFER, 1);
        out.bindBase(GL_SHADER_STORAGE_BUFFER, 2);
        program.set("width", map.width());
        program.set("height", map.height());
        program.set("strength", map.strength());
        program.set("rotation", glm::vec2(map.params().cosRotation, map.params().sinRotation));
        program.set("count", n);
        program.use();
        glDispatchCompute(n / 64, 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<glm::vec4> got(std::size_t(n) * 4);
        glGetNamedBufferSubData(out.id(), 0, GLsizeiptr(got.size() * sizeof(glm::vec4)), got.data());
        double worstDir = 0.0, worstPdf = 0.0, worstLookup = 0.0, worstUv = 0.0;
        // Lookups differ where a float's worth of difference in atan moves the bilinear weights:
        // by the steepest texel step times that, so they are measured against the brightest texel.
        const double brightest = *std::max_element(map.table().begin(), map.table().begin() + 3 * map.width() * map.height()) *
                                 map.strength();
        int texelDiffers = 0;
        auto rel = [](double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-6); };
        for (int k = 0; k < n; ++k) {
            const EnvironmentMap::Sample s = map.sample(glm::vec2(inputs[k]));
            const glm::vec4* g = &got[std::size_t(k) * 4];
            worstDir = std::max(worstDir, double(glm::length(glm::vec3(g[0]) - s.direction)));
            worstPdf = std::max(worstPdf, rel(g[0].w, s.pdf));
            worstLookup = std::max(worstLookup, double(glm::length(glm::vec3(g[1]) - s.radiance)) / brightest);
            // A float's worth of difference in acos/atan may move a point on a texel edge over it.
            const glm::vec3 q = glm::normalize(glm::vec3(inputs[k].z, inputs[k].w, inputs[k].x - 0.5f));
            const glm::vec2 size(map.width(), map.height()), uv = uvOf(map, q), guv(g[3]);
            if (glm::ivec2(uv * size) != glm::ivec2(guv * size)) {
                ++texelDiffers;
                continue;
            }
            const glm::vec3 l = map.radiance(q);
            worstPdf = std::max(worstPdf, rel(g[2].w, map.pdf(q)));
            worstLookup = std::max(worstLookup, double(glm::length(g[2] - glm::vec4(l, g[2].w))) / brightest);
            worstUv = std::max(worstUv, double(glm::length((guv - uv) * size)));
        }
        std::printf("  GLSL against C++ over %d numbers: sampled direction within %.2g, pdf within %.2g (relative);"
                    " lookups: (u, v) within %.2g texels, radiance within %.2g of the brightest texel; %d lookups on a"
                    " texel edge left out\n",
                    n, worstDir, worstPdf, worstUv, worstLookup, texelDiffers);
        QVERIFY(worstDir < 1e-5);
        QVERIFY(worstPdf < 1e-4);
        QVERIFY(worstUv < 1e-4);
        QVERIFY(worstLookup < 1e-4);
        QVERIFY(texelDiffers <= n / 500);
    }
};

QTEST_GUILESS_MAIN(EnvironmentMapTest)
#include "EnvironmentMapTest.moc"
