// `lucent video` as a user or a render farm runs it: a clip encoded and decoded back, shards
// assembled into the same video as one run, cancel leaving nothing, clear errors.
#include "ImageFile.h"
#include "export/VideoReader.h"
#include "pathtrace/DisplayTransform.h"

#include <OpenImageIO/imageio.h>

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

namespace {

struct Run
{
    int code = -1;
    QByteArray out, err;
};

Run runLucent(const QStringList& args, const QStringList& environment = {})
{
    QProcess p;
    if (!environment.isEmpty())
        p.setEnvironment(QProcess::systemEnvironment() + environment);
    p.start(QStringLiteral(LUCENT_BINARY), args);
    p.waitForFinished(600000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

const QString kScene = QStringLiteral(LUCENT_SCENES_DIR "/cesium-man/CesiumMan.glb");

/// PSNR in dB of two RGBA8 images over their RGB channels.
double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3)
            continue;
        const double d = double(a[i]) - double(b[i]);
        sum += d * d;
        ++n;
    }
    const double mse = sum / double(n);
    return mse <= 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// The frames of an image sequence folder and nothing else: no temporary left beside them.
QStringList folderEntries(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot, QDir::Name);
}

/// Every frame of a video, decoded to RGBA8.
std::vector<std::vector<std::uint8_t>> decodeAll(const QString& path)
{
    std::vector<std::vector<std::uint8_t>> frames;
    lucent::VideoReader reader;
    std::string error;
    if (!reader.open(path.toStdString(), &error))
        return frames;
    std::vector<std::uint8_t> rgba;
    while (reader.readFrame(rgba))
        frames.push_back(rgba);
    return frames;
}

/// One triangle facing the default framing, with `extension` (the LUCENT_editor extension's
/// JSON, or empty for none).
QString writeTriangle(const QString& path, const QByteArray& extension)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return QString();
    f.write(R"({"asset": {"version": "2.0"},)");
    if (!extension.isEmpty())
        f.write(R"("extensionsUsed": ["LUCENT_editor"], "extensions": {"LUCENT_editor": )" + extension + "},");
    f.write(R"("scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36,
                     "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA"}]})");
    return path;
}

/// Mean green of a PNG, 0-255.
double meanGreen(const QString& path)
{
    int w = 0, h = 0;
    std::vector<float> rgba;
    try {
        rgba = lucent::readImageRgba(path.toStdString(), &w, &h);
    } catch (const std::exception&) {
        return -1.0;
    }
    double sum = 0.0;
    for (std::size_t i = 1; i < rgba.size(); i += 4)
        sum += 255.0 * rgba[i];
    return w * h > 0 ? sum / double(w * h) : -1.0;
}

} // namespace

class VideoCommandTest : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        if (!QFileInfo::exists(kScene))
            QSKIP("the shared cesium-man scene is not present");
        QVERIFY(m_dir.isValid());
    }

    void clipDecodesBackAsRendered()
    {
        // Six frames of the walk at 12 fps: 0.5 s, 96x64, and the first frame is the still
        // `lucent render` makes of the same pose.
        const QString out = m_dir.filePath("walk.mp4");
        Run r = runLucent({"video", kScene, "-o", out, "--frames", "0:6", "--fps", "12", "--width", "96", "--height", "64"});
        QVERIFY2(r.code == 0, r.err.constData());
        lucent::VideoReader reader;
        std::string error;
        QVERIFY2(reader.open(out.toStdString(), &error), error.c_str());
        QCOMPARE(reader.width(), 96);
        QCOMPARE(reader.height(), 64);
        QCOMPARE(reader.codecName(), std::string("h264"));
        QVERIFY(std::abs(reader.fps() - 12.0) < 1e-6);
        QVERIFY2(std::abs(reader.durationSeconds() - 0.5) < 1.0 / 12.0, qPrintable(QString::number(reader.durationSeconds())));
        std::vector<std::vector<std::uint8_t>> frames;
        std::vector<std::uint8_t> rgba;
        while (reader.readFrame(rgba))
            frames.push_back(rgba);
        QCOMPARE(int(frames.size()), 6);
        QVERIFY(frames.front() != frames.back()); // the man walks

        const QString still = m_dir.filePath("still.png");
        Run s = runLucent({"render", kScene, "-o", still, "--animation", "0", "--time", "0", "--width", "96", "--height", "64"});
        QVERIFY2(s.code == 0, s.err.constData());
        int w = 0, h = 0;
        const std::vector<float> px = lucent::readImageRgba(still.toStdString(), &w, &h);
        std::vector<std::uint8_t> expected(px.size());
        for (std::size_t i = 0; i < px.size(); ++i)
            expected[i] = std::uint8_t(std::lround(std::clamp(px[i], 0.0f, 1.0f) * 255.0f));
        const double db = psnr(frames.front(), expected);
        qInfo("first frame against the still render: PSNR %.1f dB", db);
        QVERIFY2(db > 35.0, qPrintable(QString::number(db)));
    }

    void shardsAssembleIntoTheSameVideo()
    {
        // Frames 0-2 and 3-5 rendered apart (as two farm jobs would), then assembled: the
        // same bytes as the six frames encoded in one run.
        const QString frames = m_dir.filePath("frames");
        for (const char* range : {"3:6", "0:3"}) {
            Run r = runLucent({"video", kScene, "-o", frames, "--frames", range, "--fps", "12", "--width", "96", "--height", "64"});
            QVERIFY2(r.code == 0, r.err.constData());
        }
        QCOMPARE(QDir(frames).entryList({"frame_*.png"}, QDir::Files).size(), 6);
        QVERIFY(QDir(frames).entryList({".*"}, QDir::Files | QDir::Hidden).isEmpty()); // no partial frame left
        const QString assembled = m_dir.filePath("assembled.mp4"), single = m_dir.filePath("single.mp4");
        Run a = runLucent({"video", "--from-frames", frames, "-o", assembled, "--fps", "12"});
        QVERIFY2(a.code == 0, a.err.constData());
        // With the heap filled with a pattern (glibc): the bytes must not depend on what it held.
        Run b = runLucent({"video", kScene, "-o", single, "--frames", "0:6", "--fps", "12", "--width", "96", "--height", "64"},
                          {"MALLOC_PERTURB_=165"});
        QVERIFY2(b.code == 0, b.err.constData());
        const QByteArray x = readAll(assembled), y = readAll(single);
        QVERIFY(!x.isEmpty());
        QVERIFY2(x == y, qPrintable(QStringLiteral("%1 vs %2 bytes").arg(x.size()).arg(y.size())));

        // A missing shard is an error, not a shorter video.
        QVERIFY(QFile::remove(QDir(frames).filePath("frame_00004.png")));
        Run gap = runLucent({"video", "--from-frames", frames, "-o", m_dir.filePath("gap.mp4")});
        QCOMPARE(gap.code, 1);
        QVERIFY(gap.err.contains("frame 4 is missing"));
        QVERIFY(!QFileInfo::exists(m_dir.filePath("gap.mp4")));
    }

    void cancelLeavesNoFile()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("long.mp4");
        QProcess p;
        p.start(QStringLiteral(LUCENT_BINARY),
                {"video", kScene, "-o", out, "--frames", "0:500", "--fps", "24", "--width", "64", "--height", "48"});
        QVERIFY(p.waitForStarted());
        // Cancelled once it is encoding (a frame reported), as Ctrl+C or a scheduler would.
        QByteArray err;
        for (int i = 0; i < 600 && !err.contains("frame 2/"); ++i) {
            p.waitForReadyRead(100);
            err += p.readAllStandardError();
        }
        QVERIFY2(err.contains("frame 2/"), err.constData());
        p.terminate();
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 130);
        QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).isEmpty());
    }

    void framesTakeTheSavedRenderSettings_data()
    {
        QTest::addColumn<QStringList>("method");
        QTest::newRow("raster") << QStringList{"--method", "raster"};
        QTest::newRow("pt") << QStringList{"--method", "pt", "--spp", "2"};
    }

    void framesTakeTheSavedRenderSettings()
    {
        // The same triangle saved with exposure 4 and without render settings: the export's
        // frames take the file's exposure, as the viewport and `lucent render` do.
        QFETCH(QStringList, method);
        const QString tag = QString::fromLatin1(QTest::currentDataTag());
        const QString bright = writeTriangle(m_dir.filePath("bright-" + tag + ".gltf"), R"({"render": {"exposure": 4.0}})");
        const QString plain = writeTriangle(m_dir.filePath("plain-" + tag + ".gltf"), QByteArray());
        QVERIFY(!bright.isEmpty() && !plain.isEmpty());
        for (const QString& scene : {bright, plain}) {
            Run r = runLucent(QStringList{"video", scene, "--frames", "0:1", "--width", "48", "--height", "32", "-o",
                                          scene + "-frames/"} + method);
            QVERIFY2(r.code == 0, r.err.constData());
        }
        const double b = meanGreen(bright + "-frames/frame_00000.png"), p = meanGreen(plain + "-frames/frame_00000.png");
        qInfo("%s: mean green of the frame saved with exposure 4: %.1f, without settings: %.1f", qPrintable(tag), b, p);
        QVERIFY(p > 0.0);
        QVERIFY2(b > p + 20.0, "the saved exposure brightens the frame");
    }

    void exrSequenceIsLinearHdr_data()
    {
        QTest::addColumn<QStringList>("method");
        QTest::newRow("raster") << QStringList{"--method", "raster"};
        QTest::newRow("pt") << QStringList{"--method", "pt", "--spp", "4"};
    }

    void exrSequenceIsLinearHdr()
    {
        // Two frames of the built-in scene as EXR and as PNG: the EXR holds the radiance before
        // the display transform, so the renderer's transform of it gives the PNG back.
        QFETCH(QStringList, method);
        const QString tag = QString::fromLatin1(QTest::currentDataTag());
        const QString exr = m_dir.filePath("exr-" + tag), png = m_dir.filePath("png-" + tag);
        const QStringList common = QStringList{"video", "--frames", "0:2", "--width", "64", "--height", "48"} + method;
        QElapsedTimer timer;
        timer.start();
        Run e = runLucent(common + QStringList{"-o", exr, "--image-format", "exr"});
        QVERIFY2(e.code == 0, e.err.constData());
        qInfo("%s: 2 EXR frames at 64x48 in %lld ms (process included), %lld + %lld bytes", qPrintable(tag),
              timer.elapsed(), QFileInfo(exr + "/frame_00000.exr").size(), QFileInfo(exr + "/frame_00001.exr").size());
        Run p = runLucent(common + QStringList{"-o", png});
        QVERIFY2(p.code == 0, p.err.constData());
        QCOMPARE(folderEntries(exr), (QStringList{"frame_00000.exr", "frame_00001.exr"}));

        for (const char* frame : {"frame_00000", "frame_00001"}) {
            const std::string exrPath = (exr + "/" + frame + ".exr").toStdString();
            auto in = OIIO::ImageInput::open(exrPath);
            QVERIFY2(in, OIIO::geterror().c_str());
            const OIIO::ImageSpec spec = in->spec();
            in->close();
            QCOMPARE(spec.width, 64);
            QCOMPARE(spec.height, 48);
            QVERIFY(spec.nchannels == 3 || spec.nchannels == 4);
            QVERIFY2(spec.format == OIIO::TypeDesc::HALF || spec.format == OIIO::TypeDesc::FLOAT, spec.format.c_str());

            int w = 0, h = 0, pw = 0, ph = 0;
            const std::vector<float> linear = lucent::readImageRgba(exrPath, &w, &h);
            const std::vector<float> display = lucent::readImageRgba((png + "/" + frame + ".png").toStdString(), &pw, &ph);
            QCOMPARE(pw, w);
            QCOMPARE(ph, h);
            double sum = 0.0;
            int worst = 0;
            float brightest = 0.0f;
            for (std::size_t i = 0; i < linear.size(); ++i) {
                if (i % 4 == 3)
                    continue;
                const int mapped = int(std::lround(lucent::displayValue(linear[i], 1.0f) * 255.0f));
                const int shown = int(std::lround(display[i] * 255.0f));
                sum += std::abs(mapped - shown);
                worst = std::max(worst, std::abs(mapped - shown));
                brightest = std::max(brightest, linear[i]);
            }
            const double mean = sum / double(linear.size() / 4 * 3);
            qInfo("%s %s: tonemapped EXR against the PNG: mean %.4f, max %d levels of 255; brightest %.3f", qPrintable(tag),
                  frame, mean, worst, double(brightest));
            // Half floats and the GPU's own arithmetic round differently from the CPU in places.
            QVERIFY2(mean < 0.1 && worst <= 2, qPrintable(QString::number(mean)));
            // The built-in scene's lit spots reach far past display white (about 34 at this size):
            // the file keeps them, where a tonemapped image would clip at 1.
            QVERIFY2(brightest > 1.0f, qPrintable(QString::number(brightest)));
        }

        // Frame 1 rendered alone (another shard, the heap filled with a pattern) is the same file.
        const QString shard = m_dir.filePath("shard-" + tag);
        QStringList alone = common;
        alone[2] = "1:2";
        Run s = runLucent(alone + QStringList{"-o", shard, "--image-format", "exr"}, {"MALLOC_PERTURB_=165"});
        QVERIFY2(s.code == 0, s.err.constData());
        QCOMPARE(folderEntries(shard), QStringList{"frame_00001.exr"});
        const QByteArray x = readAll(exr + "/frame_00001.exr"), y = readAll(shard + "/frame_00001.exr");
        QVERIFY(!x.isEmpty());
        QVERIFY2(x == y, qPrintable(QStringLiteral("%1 vs %2 bytes").arg(x.size()).arg(y.size())));
    }

    void exrFramesAssembleLikePngFrames()
    {
        // --from-frames gives EXR frames the renderer's display transform: the same video as
        // their PNGs (raster: the GPU's transform of the same half-float target).
        const QString exr = m_dir.filePath("assemble-exr"), png = m_dir.filePath("assemble-png");
        const QStringList common{"video", "--frames", "0:2", "--width", "64", "--height", "48"};
        QVERIFY(runLucent(common + QStringList{"-o", exr, "--image-format", "exr"}).code == 0);
        QVERIFY(runLucent(common + QStringList{"-o", png}).code == 0);
        const QString fromExr = m_dir.filePath("from-exr.mp4"), fromPng = m_dir.filePath("from-png.mp4");
        Run a = runLucent({"video", "--from-frames", exr, "-o", fromExr, "--fps", "12"});
        QVERIFY2(a.code == 0, a.err.constData());
        Run b = runLucent({"video", "--from-frames", png, "-o", fromPng, "--fps", "12"});
        QVERIFY2(b.code == 0, b.err.constData());
        const auto x = decodeAll(fromExr), y = decodeAll(fromPng);
        QCOMPARE(int(x.size()), 2);
        QCOMPARE(int(y.size()), 2);
        const double db = psnr(x[0], y[0]);
        qInfo("assembled from EXR against from PNG: PSNR %.1f dB", db);
        QVERIFY2(db > 45.0, qPrintable(QString::number(db)));

        // Both kinds in one folder: which is meant is unknown, so nothing is guessed.
        QVERIFY(QFile::copy(png + "/frame_00000.png", exr + "/frame_00000.png"));
        Run both = runLucent({"video", "--from-frames", exr, "-o", m_dir.filePath("both.mp4")});
        QCOMPARE(both.code, 1);
        QVERIFY2(both.err.contains("both frame_NNNNN.png and frame_NNNNN.exr"), both.err.constData());
        QVERIFY(!QFileInfo::exists(m_dir.filePath("both.mp4")));
    }

    void exrCancelLeavesWholeFrames()
    {
        QTemporaryDir dir;
        QProcess p;
        p.start(QStringLiteral(LUCENT_BINARY), {"video", "-o", dir.path(), "--image-format", "exr", "--frames", "0:500",
                                                "--width", "64", "--height", "48"});
        QVERIFY(p.waitForStarted());
        QByteArray err;
        for (int i = 0; i < 600 && !err.contains("frame 2/"); ++i) {
            p.waitForReadyRead(100);
            err += p.readAllStandardError();
        }
        QVERIFY2(err.contains("frame 2/"), err.constData());
        p.terminate();
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 130);
        // Only whole frames under their final names, numbered from 0 without a gap.
        const QStringList files = folderEntries(dir.path());
        QVERIFY(files.size() >= 2);
        for (int i = 0; i < files.size(); ++i) {
            QCOMPARE(files[i], QString::asprintf("frame_%05d.exr", i));
            int w = 0, h = 0;
            lucent::readImageRgba(dir.filePath(files[i]).toStdString(), &w, &h);
            QCOMPARE(w, 64);
        }
    }

    void exrUsageErrors()
    {
        Run mp4 = runLucent({"video", "-o", m_dir.filePath("hdr.mp4"), "--frames", "0:2", "--image-format", "exr"});
        QCOMPARE(mp4.code, 2);
        QVERIFY2(mp4.err.contains("-o needs a folder"), mp4.err.constData());
        QVERIFY(!QFileInfo::exists(m_dir.filePath("hdr.mp4")));
        Run tiff = runLucent({"video", "-o", m_dir.filePath("tiff"), "--frames", "0:2", "--image-format", "tiff"});
        QCOMPARE(tiff.code, 2);
        QVERIFY(tiff.err.contains("png or exr"));
        Run from = runLucent({"video", "--from-frames", m_dir.path(), "-o", m_dir.filePath("f.mp4"), "--image-format", "exr"});
        QCOMPARE(from.code, 2);
        QVERIFY(from.err.contains("--image-format is for writing frames"));
    }

    void badArgumentsAreExplained()
    {
        Run odd = runLucent({"video", kScene, "-o", m_dir.filePath("odd.mp4"), "--frames", "0:2", "--width", "95"});
        QCOMPARE(odd.code, 2);
        QVERIFY(odd.err.contains("even width and height"));
        QCOMPARE(runLucent({"video", kScene, "-o", m_dir.filePath("x.mp4"), "--frames", "5:3"}).code, 2);
        QCOMPARE(runLucent({"video", kScene}).code, 2);
        Run still = runLucent({"video", "-o", m_dir.filePath("still.mp4")}); // the built-in scene has no animation
        QCOMPARE(still.code, 2);
        QVERIFY(still.err.contains("--frames"));
    }
};

QTEST_GUILESS_MAIN(VideoCommandTest)
#include "VideoCommandTest.moc"
