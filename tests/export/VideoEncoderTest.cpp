// Video export (H.264 in MP4 through FFmpeg): a moving synthetic pattern encodes and decodes back
// at its size, rate, length and quality; the bytes repeat; bad sizes and paths are refused; an
// unfinished encode leaves nothing behind; GL's bottom-up rows come out the right way up.
#include "export/VideoEncoder.h"
#include "export/VideoReader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <unistd.h>

using namespace lucent;

namespace {
constexpr int kWidth = 160, kHeight = 96, kFrames = 12, kFps = 24;

/// Frame `t` of the pattern, RGBA top-down: gradients across and down (so up and down differ),
/// a diagonal one drifting with time, and a near-white 20x20 square moving right and down.
/// (A saturated square, yellow on this blue, caps PSNR near 34.4 dB even losslessly coded:
/// yuv420p shares one chroma sample between the 2x2 pixels either side of its edges.)
std::vector<std::uint8_t> pattern(int t)
{
    std::vector<std::uint8_t> px(std::size_t(kWidth) * kHeight * 4);
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            std::uint8_t* p = &px[(std::size_t(y) * kWidth + x) * 4];
            p[0] = std::uint8_t(30 + 190 * x / (kWidth - 1));
            p[1] = std::uint8_t(20 + 200 * y / (kHeight - 1));
            p[2] = std::uint8_t(128 + 90 * std::sin((x + y + 6 * t) * 0.05));
            p[3] = 255;
        }
    }
    const int sx = 10 + 9 * t, sy = 12 + 5 * t;
    for (int y = sy; y < sy + 20; ++y)
        for (int x = sx; x < sx + 20; ++x) {
            std::uint8_t* p = &px[(std::size_t(y) * kWidth + x) * 4];
            p[0] = 250, p[1] = 250, p[2] = 250;
        }
    return px;
}

std::vector<std::uint8_t> flipped(const std::vector<std::uint8_t>& px)
{
    std::vector<std::uint8_t> out(px.size());
    const std::size_t row = std::size_t(kWidth) * 4;
    for (int y = 0; y < kHeight; ++y)
        std::copy_n(px.begin() + std::ptrdiff_t(y * row), row, out.begin() + std::ptrdiff_t((kHeight - 1 - y) * row));
    return out;
}

/// PSNR over R, G and B (alpha is always opaque).
double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3)
            continue;
        const double d = double(a[i]) - double(b[i]);
        sum += d * d;
    }
    const double mse = sum / (double(a.size()) * 0.75);
    return mse == 0.0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

VideoOptions options()
{
    VideoOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.fpsNumerator = kFps;
    return o;
}

/// Encodes the pattern (bottom-up rows when asked); empty error on success.
QString encode(const QString& path, bool bottomUp = false, VideoOptions o = options())
{
    VideoEncoder encoder;
    std::string error;
    if (!encoder.open(path.toStdString(), o, &error))
        return QString::fromStdString(error);
    for (int t = 0; t < kFrames; ++t) {
        std::vector<std::uint8_t> px = pattern(t);
        if (bottomUp)
            px = flipped(px);
        if (!encoder.addFrame(px.data(), bottomUp, &error))
            return QString::fromStdString(error);
    }
    if (encoder.framesWritten() != kFrames)
        return "framesWritten " + QString::number(encoder.framesWritten());
    return encoder.finish(&error) ? QString() : QString::fromStdString(error);
}

QByteArray bytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Every name in the folder, hidden ones (the encoder's temporaries) included.
QStringList entries(const QString& dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot);
}
} // namespace

class VideoEncoderTest : public QObject
{
    Q_OBJECT
private slots:
    void roundTrip()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("pattern.mp4");
        QCOMPARE(encode(path), QString());
        QCOMPARE(entries(dir.path()), QStringList{"pattern.mp4"});

        VideoReader reader;
        std::string error;
        QVERIFY2(reader.open(path.toStdString(), &error), error.c_str());
        QCOMPARE(reader.width(), kWidth);
        QCOMPARE(reader.height(), kHeight);
        QCOMPARE(reader.fps(), double(kFps));
        QVERIFY2(std::abs(reader.durationSeconds() - 0.5) < 1.0 / kFps,
                 qPrintable(QString::number(reader.durationSeconds())));
        QCOMPARE(reader.codecName(), std::string("h264"));
        QCOMPARE(reader.pixelFormatName(), std::string("yuv420p"));

        int frames = 0;
        double minPsnr = 1e9;
        std::vector<std::uint8_t> rgba;
        while (reader.readFrame(rgba)) {
            QVERIFY(frames < kFrames);
            QCOMPARE(rgba.size(), std::size_t(kWidth) * kHeight * 4);
            minPsnr = std::min(minPsnr, psnr(rgba, pattern(frames)));
            ++frames;
        }
        QCOMPARE(frames, kFrames);
        qInfo("%d frames %dx%d, %lld bytes, duration %.4f s, min PSNR %.2f dB", frames, kWidth, kHeight,
              QFileInfo(path).size(), reader.durationSeconds(), minPsnr);
        QVERIFY2(minPsnr > 35.0, qPrintable(QString::number(minPsnr)));
    }

    void sameFramesSameBytes()
    {
        QTemporaryDir dir;
        QCOMPARE(encode(dir.filePath("a.mp4")), QString());
        QCOMPARE(encode(dir.filePath("b.mp4")), QString());
        const QByteArray a = bytes(dir.filePath("a.mp4"));
        QVERIFY(a.size() > 1000);
        QVERIFY(a == bytes(dir.filePath("b.mp4")));
        // A lower quality gives another file: the comparison can tell files apart.
        VideoOptions rough = options();
        rough.crf = 40;
        QCOMPARE(encode(dir.filePath("c.mp4"), false, rough), QString());
        const QByteArray c = bytes(dir.filePath("c.mp4"));
        QVERIFY(!c.isEmpty() && c.size() < a.size());
        qInfo("crf 18: %lld bytes, crf 40: %lld bytes", qlonglong(a.size()), qlonglong(c.size()));
    }

    void bottomUpRowsComeOutUpright()
    {
        QTemporaryDir dir;
        QCOMPARE(encode(dir.filePath("up.mp4"), true), QString());
        QCOMPARE(encode(dir.filePath("down.mp4"), false), QString());
        // Flipped rows read bottom-up are the same picture, so the same bytes.
        QVERIFY(bytes(dir.filePath("up.mp4")) == bytes(dir.filePath("down.mp4")));

        VideoReader reader;
        std::string error;
        QVERIFY2(reader.open(dir.filePath("up.mp4").toStdString(), &error), error.c_str());
        std::vector<std::uint8_t> rgba;
        QVERIFY(reader.readFrame(rgba));
        const double upright = psnr(rgba, pattern(0));
        const double upsideDown = psnr(rgba, flipped(pattern(0)));
        QVERIFY2(upright > 35.0 && upsideDown < 20.0,
                 qPrintable(QString("%1 %2").arg(upright).arg(upsideDown)));
    }

    void bitrateReplacesCrf()
    {
        QTemporaryDir dir;
        VideoOptions low = options();
        low.bitrate = 50'000;
        QCOMPARE(encode(dir.filePath("low.mp4"), false, low), QString());
        VideoOptions high = options();
        high.bitrate = 2'000'000;
        QCOMPARE(encode(dir.filePath("high.mp4"), false, high), QString());
        const qint64 lowSize = QFileInfo(dir.filePath("low.mp4")).size();
        const qint64 highSize = QFileInfo(dir.filePath("high.mp4")).size();
        qInfo("50 kbit/s: %lld bytes, 2 Mbit/s: %lld bytes", lowSize, highSize);
        QVERIFY(lowSize > 0 && lowSize * 3 < highSize);
    }

    void oddSizeRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("odd.mp4");
        for (auto [w, h] : {std::pair{161, 96}, std::pair{160, 95}, std::pair{0, 96}}) {
            VideoOptions o = options();
            o.width = w;
            o.height = h;
            VideoEncoder encoder;
            std::string error;
            QVERIFY(!encoder.open(path.toStdString(), o, &error));
            QVERIFY2(QString::fromStdString(error).contains("even"), error.c_str());
            std::vector<std::uint8_t> px(std::size_t(kWidth) * kHeight * 4);
            QVERIFY(!encoder.addFrame(px.data(), false, &error));
            QVERIFY(!encoder.finish(&error));
        }
        QCOMPARE(entries(dir.path()), QStringList());
    }

    void unfinishedEncodesLeaveNothing()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath("unfinished.mp4");
        const std::vector<std::uint8_t> px = pattern(0);
        std::string error;
        {
            VideoEncoder encoder;
            QVERIFY2(encoder.open(path.toStdString(), options(), &error), error.c_str());
            QVERIFY(encoder.addFrame(px.data(), false, &error));
            // The temporary exists while encoding, hidden, beside the target.
            const QStringList during = entries(dir.path());
            QCOMPARE(during.size(), 1);
            QVERIFY2(during[0].startsWith(".unfinished.mp4."), qPrintable(during[0]));
            encoder.cancel();
            QCOMPARE(entries(dir.path()), QStringList());
            QVERIFY(!encoder.addFrame(px.data(), false, &error));
            QVERIFY(!encoder.finish(&error));
        }
        {
            VideoEncoder encoder;
            QVERIFY2(encoder.open(path.toStdString(), options(), &error), error.c_str());
            for (int t = 0; t < 3; ++t)
                QVERIFY(encoder.addFrame(px.data(), false, &error));
            QCOMPARE(entries(dir.path()).size(), 1);
        } // destroyed without finish()
        QCOMPARE(entries(dir.path()), QStringList());
        {
            VideoEncoder encoder; // finish() with no frames is an error, not an empty video
            QVERIFY2(encoder.open(path.toStdString(), options(), &error), error.c_str());
            QVERIFY(!encoder.finish(&error));
            QVERIFY2(QString::fromStdString(error).contains("no frames"), error.c_str());
        }
        QCOMPARE(entries(dir.path()), QStringList());
    }

    void unwritablePathRefused()
    {
        QTemporaryDir dir;
        // A path below a regular file cannot be created even by root (CI runs as root).
        QFile blocker(dir.filePath("blocker"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        const std::string path = dir.filePath("blocker/out.mp4").toStdString();
        VideoEncoder encoder;
        std::string error;
        QVERIFY(!encoder.open(path, options(), &error));
        QCOMPARE(error, "cannot write " + path + ": Not a directory");
        QCOMPARE(entries(dir.path()), QStringList{"blocker"});

        if (geteuid() != 0) { // permissions bind everyone else
            const QString locked = dir.filePath("locked");
            QVERIFY(QDir().mkdir(locked));
            QFile::setPermissions(locked, QFile::ReadOwner | QFile::ExeOwner);
            const std::string lockedPath = (locked + "/out.mp4").toStdString();
            QVERIFY(!encoder.open(lockedPath, options(), &error));
            QCOMPARE(error, "cannot write " + lockedPath + ": Permission denied");
            QCOMPARE(entries(locked), QStringList());
            QFile::setPermissions(locked, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        }
    }

    void missingFileRefusedByReader()
    {
        VideoReader reader;
        std::string error;
        QVERIFY(!reader.open("/nonexistent/clip.mp4", &error));
        QVERIFY2(QString::fromStdString(error).startsWith("cannot open /nonexistent/clip.mp4"), error.c_str());
        std::vector<std::uint8_t> rgba;
        QVERIFY(!reader.readFrame(rgba));
    }
};

QTEST_GUILESS_MAIN(VideoEncoderTest)
#include "VideoEncoderTest.moc"
