// `lucent video` as a user or a render farm runs it: a clip encoded and decoded back, shards
// assembled into the same video as one run, cancel leaving nothing, clear errors.
#include "ImageFile.h"
#include "export/VideoReader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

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
