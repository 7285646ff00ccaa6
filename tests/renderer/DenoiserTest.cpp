// The denoisers against synthetic scenes with a known clean image: the edge-avoiding filter must
// cut the error by a stated factor on Gaussian and Monte-Carlo-like noise, keep albedo/normal edges
// and albedo texture sharp, leave constant and noise-free images alone, survive NaN/inf input and
// give the same bytes on every run and thread count.
#include "DenoiserTestImages.h"
#include "denoise/EdgeAvoidingDenoiser.h"
#include "denoise/PfmFile.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <bit>

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

using namespace lucent;
using namespace lucent::test;

class DenoiserTest : public QObject
{
    Q_OBJECT

private slots:
    void reducesGaussianNoise();
    void reducesMonteCarloNoise();
    void keepsEdges();
    void keepsAlbedoTexture();
    void keepsConstantImage();
    void keepsNoiseFreeImage();
    void keepsBackground();
    void sanitisesBadInput();
    void isDeterministic();
    void rejectsMismatchedGuides();
    void timesHd();
    void pfmRoundTrip();
    void pfmReadsOtherLayouts();
    void pfmRejectsBadFiles();
};

void DenoiserTest::reducesGaussianNoise()
{
    const DenoiseScene s = twoSurfaces(256, 192);
    const DenoiseImage noisy = gaussianNoise(s, 0.3f, 1);
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(noisy, s.albedo, s.normal);
    const double before = rmse(noisy, s.clean), after = rmse(out, s.clean);
    qInfo("gaussian 30%%: rmse %.5f -> %.5f (%.2fx)", before, after, before / after);
    QVERIFY(after * 3.0 <= before);
}

void DenoiserTest::reducesMonteCarloNoise()
{
    const DenoiseScene s = twoSurfaces(256, 192);
    const DenoiseImage noisy = monteCarloNoise(s, 4, 2);
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(noisy, s.albedo, s.normal);
    const double before = rmse(noisy, s.clean), after = rmse(out, s.clean);
    qInfo("monte carlo 4 spp: rmse %.5f -> %.5f (%.2fx)", before, after, before / after);
    QVERIFY(after * 3.0 <= before);
}

void DenoiserTest::keepsEdges()
{
    // The band of 3 columns either side of the split, where a filter that ignores the guides
    // mixes the two surfaces.
    const DenoiseScene s = twoSurfaces(256, 192);
    const DenoiseImage noisy = monteCarloNoise(s, 4, 3);
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(noisy, s.albedo, s.normal);
    const int x0 = s.edgeX - 3, x1 = s.edgeX + 3;
    const double bandBefore = rmseInColumns(noisy, s.clean, s.normal, x0, x1);
    const double band = rmseInColumns(out, s.clean, s.normal, x0, x1);
    const double interior = rmseInColumns(out, s.clean, s.normal, 0, x0 - 20) * 0.5 +
                            rmseInColumns(out, s.clean, s.normal, x1 + 20, s.clean.width) * 0.5;
    // The same filter with no guides at all: it can only see luminance, and blurs the edge.
    const DenoiseImage blind = EdgeAvoidingDenoiser().denoise(noisy, DenoiseImage(), DenoiseImage());
    const double bandBlind = rmseInColumns(blind, s.clean, s.normal, x0, x1);
    qInfo("edge band rmse: noisy %.5f, guided %.5f, unguided %.5f; guided interior %.5f", bandBefore, band,
          bandBlind, interior);
    QVERIFY(band * 3.0 <= bandBefore);
    QVERIFY(band <= 1.5 * interior);
    QVERIFY(band * 2.0 <= bandBlind);
}

void DenoiserTest::keepsAlbedoTexture()
{
    // A 2-pixel checkerboard is the finest texture there is; demodulation must keep every square.
    const DenoiseScene s = checkerPlane(192, 192, 2);
    const DenoiseImage noisy = monteCarloNoise(s, 4, 4);
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(noisy, s.albedo, s.normal);
    EdgeAvoidingSettings plain;
    plain.demodulateAlbedo = false;
    const DenoiseImage undemodulated = EdgeAvoidingDenoiser(plain).denoise(noisy, s.albedo, s.normal);
    const double before = rmse(noisy, s.clean), after = rmse(out, s.clean), without = rmse(undemodulated, s.clean);
    qInfo("checker 2px, 4 spp: rmse %.5f -> %.5f (%.2fx); without demodulation %.5f", before, after, before / after,
          without);
    QVERIFY(after * 3.0 <= before);
    QVERIFY(after < without);
}

void DenoiserTest::keepsConstantImage()
{
    const glm::vec3 c(0.3f, 1.7f, 12.0f);
    const DenoiseImage colour(97, 61, c), albedo(97, 61, glm::vec3(0.5f)), normal(97, 61, glm::vec3(0, 0, 1));
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(colour, albedo, normal);
    float worst = 0.0f;
    for (std::size_t i = 0; i < out.rgb.size(); ++i)
        worst = std::max(worst, std::abs(out.rgb[i] - colour.rgb[i]) / colour.rgb[i]);
    qInfo("constant image: largest relative change %.3g", double(worst));
    QVERIFY(worst < 1e-5f);
}

void DenoiserTest::keepsNoiseFreeImage()
{
    const DenoiseScene s = twoSurfaces(256, 192);
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(s.clean, s.albedo, s.normal);
    const double relative = rmse(out, s.clean) / rmsOfSurface(s.clean, s.normal);
    qInfo("noise-free image: rmse %.3g of the image's rms", relative);
    QVERIFY(relative < 0.01);
}

void DenoiserTest::keepsBackground()
{
    const DenoiseScene s = twoSurfaces(128, 96, 16);
    const DenoiseImage noisy = gaussianNoise(s, 0.3f, 5);
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(noisy, s.albedo, s.normal);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < s.clean.width; ++x)
            QCOMPARE(out.at(x, y), s.clean.at(x, y));
}

void DenoiserTest::sanitisesBadInput()
{
    const DenoiseScene s = twoSurfaces(64, 48, 4);
    DenoiseImage colour = gaussianNoise(s, 0.3f, 6), albedo = s.albedo, normal = s.normal;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    colour.set(10, 10, glm::vec3(nan, 1.0f, 1.0f));
    colour.set(11, 10, glm::vec3(inf, inf, inf));
    colour.set(12, 10, glm::vec3(-inf, -5.0f, 0.5f));
    colour.set(13, 10, glm::vec3(3e38f, 3e38f, 3e38f));
    albedo.set(20, 20, glm::vec3(nan, 2.0f, -1.0f));
    normal.set(21, 20, glm::vec3(nan, 0.0f, 1.0f));
    normal.set(22, 20, glm::vec3(inf, -inf, 0.0f));
    const DenoiseImage out = EdgeAvoidingDenoiser().denoise(colour, albedo, normal);
    for (float v : out.rgb)
        QVERIFY2(std::isfinite(v) && v >= 0.0f, qPrintable(QString::number(double(v))));
}

void DenoiserTest::isDeterministic()
{
    const DenoiseScene s = twoSurfaces(200, 150);
    const DenoiseImage noisy = monteCarloNoise(s, 2, 7);
    EdgeAvoidingSettings one, two, three;
    one.threads = 1;
    two.threads = 2;
    three.threads = 3;
    const DenoiseImage a = EdgeAvoidingDenoiser(one).denoise(noisy, s.albedo, s.normal);
    QVERIFY(a.rgb == EdgeAvoidingDenoiser(two).denoise(noisy, s.albedo, s.normal).rgb);
    QVERIFY(a.rgb == EdgeAvoidingDenoiser(three).denoise(noisy, s.albedo, s.normal).rgb);
    QVERIFY(a.rgb == EdgeAvoidingDenoiser(one).denoise(noisy, s.albedo, s.normal).rgb);
}

void DenoiserTest::rejectsMismatchedGuides()
{
    const DenoiseImage colour(8, 8), albedo(8, 7), normal(8, 8);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, EdgeAvoidingDenoiser().denoise(colour, albedo, normal));
    DenoiseImage broken(8, 8);
    broken.rgb.pop_back();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, EdgeAvoidingDenoiser().denoise(broken, DenoiseImage(), DenoiseImage()));
    QVERIFY(EdgeAvoidingDenoiser().denoise(DenoiseImage(), DenoiseImage(), DenoiseImage()).empty());
}

void DenoiserTest::timesHd()
{
    const DenoiseScene s = twoSurfaces(1280, 720, 40);
    const DenoiseImage noisy = monteCarloNoise(s, 4, 8);
    EdgeAvoidingSettings settings;
    settings.threads = 2;
    // Processor time next to wall time: on a busy machine the wall time says little.
    const std::clock_t cpuStart = std::clock();
    const auto start = std::chrono::steady_clock::now();
    const DenoiseImage out = EdgeAvoidingDenoiser(settings).denoise(noisy, s.albedo, s.normal);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    const double megapixels = 1280.0 * 720.0 / 1e6;
    qInfo("1280x720, 2 threads: %.3f s wall (%.3f s per megapixel), %.3f s processor (%.3f per megapixel); "
          "rmse %.5f -> %.5f",
          seconds, seconds / megapixels, cpu, cpu / megapixels, rmse(noisy, s.clean), rmse(out, s.clean));
    QVERIFY(rmse(out, s.clean) * 3.0 <= rmse(noisy, s.clean));
}

namespace {
void writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

QByteArray floatBytes(float v, bool bigEndian)
{
    QByteArray b(4, 0);
    const std::uint32_t u = std::bit_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i)
        b[bigEndian ? 3 - i : i] = char((u >> (8 * i)) & 0xffu);
    return b;
}
} // namespace

void DenoiserTest::pfmRoundTrip()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // Awkward values: negative, zero, denormal, huge, infinite; and a size that is not square.
    DenoiseImage image(5, 3);
    const float values[] = {0.0f, -0.0f, 1.5f, -2.25f, 1e-40f, 3e38f, std::numeric_limits<float>::infinity(), 0.1f};
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = values[i % 8] * (i % 8 < 2 ? 1.0f : 1.0f + float(i) / 64.0f);
    const std::string path = dir.filePath("round.pfm").toStdString();
    writePfm(path, image);
    const DenoiseImage back = readPfm(path);
    QCOMPARE(back.width, 5);
    QCOMPARE(back.height, 3);
    QVERIFY(std::memcmp(back.rgb.data(), image.rgb.data(), image.rgb.size() * sizeof(float)) == 0);
    // The file stores rows bottom-up: its first pixel is the image's bottom-left one.
    QFile f(QString::fromStdString(path));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.startsWith("PF\n5 3\n-1.0\n"));
    const int header = int(std::strlen("PF\n5 3\n-1.0\n"));
    QCOMPARE(bytes.size(), header + 5 * 3 * 12);
    QCOMPARE(bytes.mid(header, 4), floatBytes(image.at(0, 2).x, false));
}

void DenoiserTest::pfmReadsOtherLayouts()
{
    QTemporaryDir dir;
    // Big-endian colour, 1x2: file row 0 is the bottom row.
    QByteArray big = "PF\n1 2\n1.0\n";
    for (float v : {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f})
        big += floatBytes(v, true);
    writeBytes(dir.filePath("big.pfm"), big);
    const DenoiseImage b = readPfm(dir.filePath("big.pfm").toStdString());
    QCOMPARE(b.width, 1);
    QCOMPARE(b.height, 2);
    QCOMPARE(b.at(0, 1), glm::vec3(1, 2, 3));
    QCOMPARE(b.at(0, 0), glm::vec3(4, 5, 6));
    // Grey, little-endian, header with extra whitespace: the value goes to all three channels.
    QByteArray grey = "Pf\n2   1\n-0.5\n";
    grey += floatBytes(0.25f, false);
    grey += floatBytes(7.0f, false);
    writeBytes(dir.filePath("grey.pfm"), grey);
    const DenoiseImage g = readPfm(dir.filePath("grey.pfm").toStdString());
    QCOMPARE(g.at(0, 0), glm::vec3(0.25f));
    QCOMPARE(g.at(1, 0), glm::vec3(7.0f));
}

void DenoiserTest::pfmRejectsBadFiles()
{
    QTemporaryDir dir;
    const auto rejects = [&](const char* name, const QByteArray& bytes) {
        writeBytes(dir.filePath(name), bytes);
        bool threw = false;
        try {
            readPfm(dir.filePath(name).toStdString());
        } catch (const std::runtime_error&) {
            threw = true;
        }
        return threw;
    };
    QVERIFY(rejects("truncated.pfm", "PF\n2 2\n-1.0\n" + QByteArray(47, 0)));
    QVERIFY(rejects("magic.pfm", "P6\n2 2\n255\n" + QByteArray(12, 0)));
    QVERIFY(rejects("dims.pfm", "PF\n-2 2\n-1.0\n" + QByteArray(48, 0)));
    QVERIFY(rejects("huge.pfm", "PF\n99999999 99999999\n-1.0\n"));
    QVERIFY(rejects("scale.pfm", "PF\n1 1\n0\n" + QByteArray(12, 0)));
    QVERIFY(rejects("empty.pfm", QByteArray()));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, readPfm(dir.filePath("missing.pfm").toStdString()));
    QVERIFY_THROWS_EXCEPTION(std::runtime_error, writePfm(dir.filePath("no/such/dir.pfm").toStdString(), DenoiseImage(2, 2)));
    // The exact size is accepted (a one-byte-short file was rejected above).
    QVERIFY(!rejects("exact.pfm", "PF\n2 2\n-1.0\n" + QByteArray(48, 0)));
}

QTEST_GUILESS_MAIN(DenoiserTest)
#include "DenoiserTest.moc"
