// Image decoding: real PNGs decode, and a header claiming a giant image is refused before any
// allocation (a decompression bomb in a few bytes).
#include "io/ImageDecoder.h"

#include <QBuffer>
#include <QImage>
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

/// A valid 1x1 PNG whose IHDR is rewritten to claim w x h.
QByteArray lyingPng(quint32 w, quint32 h)
{
    QByteArray b = png(1, 1);
    // Signature (8) + chunk length (4) + "IHDR" (4): width and height follow, big-endian.
    for (int i = 0; i < 4; ++i) {
        b[16 + i] = char((w >> (24 - 8 * i)) & 0xff);
        b[20 + i] = char((h >> (24 - 8 * i)) & 0xff);
    }
    return b;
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
        // Far over stb's own limit: refused too (by stb's header check).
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
