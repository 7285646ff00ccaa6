// Image decoding (OpenImageIO): real PNGs decode, and a header claiming a giant image is refused before any
// allocation (a decompression bomb in a few bytes).
#include "io/ImageDecoder.h"

#include <OpenImageIO/imageio.h>

#include <QBuffer>
#include <QFile>
#include <QTemporaryDir>
#include <QImage>
#include <QFileInfo>
#include <QTest>

using namespace lucent;

namespace {
QByteArray png(int w, int h)
{
    QImage img(w, h, QImage::Format_RGBA8888);
    img.fill(QColor(10, 20, 30, 255));
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "PNG");
    return bytes;
}

/// CRC-32 as PNG chunks use it (ISO 3309, polynomial 0xEDB88320).
quint32 crc32(const char* data, int size)
{
    quint32 c = 0xffffffffu;
    for (int i = 0; i < size; ++i) {
        c ^= quint8(data[i]);
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

/// A valid 1x1 PNG whose IHDR is rewritten to claim w x h, with a correct chunk CRC, so only
/// the size gives it away (a decoder that checks CRCs must still refuse it by size).
QByteArray lyingPng(quint32 w, quint32 h)
{
    QByteArray b = png(1, 1);
    // Signature (8) + chunk length (4) + "IHDR" (4): width and height follow, big-endian.
    auto put = [&](int at, quint32 v) {
        for (int i = 0; i < 4; ++i)
            b[at + i] = char((v >> (24 - 8 * i)) & 0xff);
    };
    put(16, w);
    put(20, h);
    put(29, crc32(b.constData() + 12, 4 + 13)); // over "IHDR" and its 13 data bytes
    return b;
}
/// A 16x16 image written by OpenImageIO: its top-left 8x8 block (one JPEG block, so chroma
/// subsampling leaves it alone) is (200, 100, 50) with alpha 51: colour that is not multiplied
/// down to 40, 20, 10 shows the decoder kept glTF's unassociated alpha. The rest is 0.5 grey.
QByteArray written(const QString& file, int channels, OIIO::TypeDesc type, const char* compression)
{
    std::vector<float> px(16 * 16 * std::size_t(channels), 0.5f);
    const float first[4] = {200 / 255.0f, 100 / 255.0f, 50 / 255.0f, 51 / 255.0f};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < channels; ++c)
                px[std::size_t((y * 16 + x) * channels + c)] = channels == 1 ? first[0] : first[c];
    auto out = OIIO::ImageOutput::create(file.toStdString());
    if (!out)
        return {};
    OIIO::ImageSpec spec(16, 16, channels, type);
    if (channels == 4)
        spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (compression)
        spec.attribute("compression", compression);
    if (!out->open(file.toStdString(), spec) || !out->write_image(OIIO::TypeDesc::FLOAT, px.data()))
        return {};
    out->close();
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
} // namespace

class ImageDecoderTest : public QObject
{
    Q_OBJECT
private slots:
    void decodesPng()
    {
        QByteArray b = png(3, 2);
        std::string err;
        auto px = decodeImage(reinterpret_cast<const std::uint8_t*>(b.data()), std::size_t(b.size()), &err);
        QVERIFY2(px, err.c_str());
        QCOMPARE(px->width, 3);
        QCOMPARE(px->height, 2);
        QCOMPARE(int(px->rgba[0]), 10);
        QCOMPARE(int(px->rgba[2]), 30);
        // And back: encodePng gives bytes that decode to the same pixels.
        auto again = encodePng(*px);
        auto px2 = decodeImage(again->data(), again->size(), &err);
        QVERIFY(px2 && px2->rgba == px->rgba);
    }

    void decodesEveryFormat_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("channels");
        QTest::addColumn<int>("type");
        QTest::addColumn<QString>("compression");
        QTest::addColumn<int>("tolerance"); // in 8-bit steps
        QTest::addColumn<bool>("keepsAlpha");
        QTest::newRow("png rgba8") << "a.png" << 4 << int(OIIO::TypeDesc::UINT8) << "" << 0 << true;
        QTest::newRow("png grey16") << "b.png" << 1 << int(OIIO::TypeDesc::UINT16) << "" << 1 << false;
        QTest::newRow("jpeg rgb") << "c.jpg" << 3 << int(OIIO::TypeDesc::UINT8) << "" << 4 << false;
        // RGB: OpenImageIO 2.4's WebP writer mangles colour under partial alpha (its reader is fine).
        QTest::newRow("webp rgb lossless") << "d.webp" << 3 << int(OIIO::TypeDesc::UINT8) << "lossless" << 2 << false;
        QTest::newRow("hdr rgb float") << "e.hdr" << 3 << int(OIIO::TypeDesc::FLOAT) << "" << 2 << false;
        QTest::newRow("exr rgba half") << "f.exr" << 4 << int(OIIO::TypeDesc::HALF) << "" << 1 << false;
        QTest::newRow("tga rgba (no signature)") << "g.tga" << 4 << int(OIIO::TypeDesc::UINT8) << "" << 0 << true;
        QTest::newRow("bmp rgb") << "h.bmp" << 3 << int(OIIO::TypeDesc::UINT8) << "" << 0 << false;
    }

    void decodesEveryFormat()
    {
        QFETCH(QString, file);
        QFETCH(int, channels);
        QFETCH(int, type);
        QFETCH(QString, compression);
        QFETCH(int, tolerance);
        QFETCH(bool, keepsAlpha);
        QTemporaryDir dir;
        const QByteArray bytes = written(dir.filePath(file), channels, OIIO::TypeDesc(OIIO::TypeDesc::BASETYPE(type)),
                                         compression.isEmpty() ? nullptr : qPrintable(compression));
        QVERIFY2(!bytes.isEmpty(), "OpenImageIO could not write the test image");
        std::string err;
        // The extension is only a hint, needed by formats without a signature (TGA).
        auto px = decodeImage(reinterpret_cast<const std::uint8_t*>(bytes.data()), std::size_t(bytes.size()), &err,
                              QFileInfo(file).suffix().toStdString());
        QVERIFY2(px, err.c_str());
        QCOMPARE(px->width, 16);
        QCOMPARE(px->height, 16);
        QCOMPARE(px->rgba.size(), std::size_t(16 * 16 * 4));
        const int expected[4] = {200, channels == 1 ? 200 : 100, channels == 1 ? 200 : 50, channels == 4 ? 51 : 255};
        for (int c = 0; c < 3; ++c)
            QVERIFY2(std::abs(int(px->rgba[std::size_t(c)]) - expected[c]) <= tolerance,
                     qPrintable(QString("channel %1: %2, expected %3").arg(c).arg(px->rgba[std::size_t(c)]).arg(expected[c])));
        QVERIFY(std::abs(int(px->rgba[3]) - expected[3]) <= (keepsAlpha ? 0 : 1));
        // The far corner is 0.5 grey (128 in 8 bits).
        QVERIFY(std::abs(int(px->rgba[4 * (16 * 16 - 1)]) - 128) <= tolerance + 1);
    }

    void refusesGiantHeaders()
    {
        // Over our limits: refused by name, before decoding.
        for (auto [w, h] : {std::pair{16400u, 100u}, std::pair{16384u, 16384u}, std::pair{12000u, 12000u}}) {
            QByteArray b = lyingPng(w, h);
            std::string err;
            auto px = decodeImage(reinterpret_cast<const std::uint8_t*>(b.data()), std::size_t(b.size()), &err);
            QVERIFY(!px);
            QVERIFY2(err.find("larger than") != std::string::npos, err.c_str());
        }
        // Far over the PNG format's own limit: refused too (by libpng's header check).
        QByteArray b = lyingPng(100000000u, 10u);
        std::string err;
        QVERIFY(!decodeImage(reinterpret_cast<const std::uint8_t*>(b.data()), std::size_t(b.size()), &err));
        QVERIFY(!err.empty());
    }

    void garbageIsAnError()
    {
        const std::uint8_t junk[16] = {1, 2, 3};
        std::string err;
        QVERIFY(!decodeImage(junk, sizeof junk, &err));
        QVERIFY(!err.empty());
    }
};

QTEST_GUILESS_MAIN(ImageDecoderTest)
#include "ImageDecoderTest.moc"
