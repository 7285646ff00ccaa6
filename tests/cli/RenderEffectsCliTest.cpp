// `lucent render`'s display options as a user runs them: --ssao darkens the built-in scene's
// contact regions and brightens nothing, --taa changes the edges and keeps the mean, --tonemapper agx changes the PNG (raster and path
// traced) but not the EXR's linear radiance, --exposure brightens, bad values exit 2 and write
// nothing. A file saved with render settings renders with them (--default-settings: without),
// the options still changing them. `lucent info --gpu` lists every effect and optional GL path.
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {
int lucent(const QStringList& args, QByteArray* err = nullptr)
{
    QProcess p;
    p.start(QStringLiteral(LUCENT_BINARY), args);
    p.waitForFinished(300000);
    if (err)
        *err = p.readAllStandardError();
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

/// Per-pixel comparison of two images of one size: how many pixels got darker or brighter by
/// more than 2 levels in green, and the mean green of each.
struct Comparison
{
    int darker = 0, brighter = 0;
    double meanA = 0.0, meanB = 0.0;
};

Comparison compare(const QString& a, const QString& b)
{
    const QImage ia(a), ib(b);
    Comparison c;
    if (ia.isNull() || ia.size() != ib.size())
        return c;
    for (int y = 0; y < ia.height(); ++y)
        for (int x = 0; x < ia.width(); ++x) {
            const int ga = qGreen(ia.pixel(x, y)), gb = qGreen(ib.pixel(x, y));
            c.darker += gb < ga - 2;
            c.brighter += gb > ga + 2;
            c.meanA += ga;
            c.meanB += gb;
        }
    const double n = double(ia.width()) * ia.height();
    c.meanA /= n;
    c.meanB /= n;
    return c;
}
} // namespace

class RenderEffectsCliTest : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString path(const char* name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    /// One triangle 3 m in front of the default framing, `extra` JSON members before the scene.
    bool writeTriangle(const char* name, const QByteArray& extra = QByteArray())
    {
        QFile f(path(name));
        if (!f.open(QIODevice::WriteOnly))
            return false;
        f.write(R"({"asset": {"version": "2.0"}, )" + extra + R"(
            "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "translation": [0, 0, -3]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "min": [-1, -1, 0], "max": [1, 1, 0]}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "buffers": [{"byteLength": 36,
                         "uri": "data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAAAAAAAAgD8AAAAA"}]})");
        return true;
    }

    int render(const char* name, QStringList extra)
    {
        QByteArray err;
        const int code = lucent(QStringList{"render", "-o", path(name), "--width", "160", "--height", "90"} + extra, &err);
        if (code != 0)
            qWarning("%s", err.constData());
        return code;
    }

private slots:
    void ssaoOnlyDarkens()
    {
        QCOMPARE(render("plain.png", {}), 0);
        QCOMPARE(render("ssao.png", {"--ssao", "--ssao-radius", "0.5"}), 0);
        const Comparison c = compare(path("plain.png"), path("ssao.png"));
        qInfo("--ssao: %d of 14400 pixels darker, %d brighter; mean green %.2f -> %.2f", c.darker, c.brighter, c.meanA, c.meanB);
        QVERIFY2(c.darker > 50, "the built-in scene's contact regions darken");
        QCOMPARE(c.brighter, 0);
        QVERIFY(c.meanB < c.meanA);
    }

    void taaSmoothsEdgesAndKeepsTheMean()
    {
        QCOMPARE(render("plain.png", {}), 0);
        QCOMPARE(render("taa.png", {"--taa"}), 0);
        const Comparison c = compare(path("plain.png"), path("taa.png"));
        qInfo("--taa: %d pixels darker, %d brighter; mean green %.2f -> %.2f", c.darker, c.brighter, c.meanA, c.meanB);
        QVERIFY2(c.darker + c.brighter > 100, "edges are resolved from 16 jittered frames");
        QVERIFY2(c.darker + c.brighter < 14400 / 4, "flat regions stay as they were");
        QVERIFY(std::abs(c.meanA - c.meanB) < 1.5);
    }

    void tonemapperAndExposureChangeOnlyTheDisplay()
    {
        QCOMPARE(render("aces.png", {}), 0);
        QCOMPARE(render("agx.png", {"--tonemapper", "agx"}), 0);
        const Comparison t = compare(path("aces.png"), path("agx.png"));
        QVERIFY2(t.darker + t.brighter > 1000, "AgX is a different curve");
        QCOMPARE(render("bright.png", {"--exposure", "4"}), 0);
        const Comparison e = compare(path("aces.png"), path("bright.png"));
        QVERIFY(e.brighter > 1000 && e.darker == 0);
        // The path tracer's PNG takes the same display transform.
        QCOMPARE(render("pt-aces.png", {"--method", "pt", "--spp", "2", "--seed", "3"}), 0);
        QCOMPARE(render("pt-agx.png", {"--method", "pt", "--spp", "2", "--seed", "3", "--tonemapper", "agx"}), 0);
        const Comparison p = compare(path("pt-aces.png"), path("pt-agx.png"));
        QVERIFY2(p.darker + p.brighter > 1000, "the path tracer's PNG follows --tonemapper");
        // EXR is linear radiance: the display transform does not enter it.
        QCOMPARE(render("aces.exr", {}), 0);
        QCOMPARE(render("agx.exr", {"--tonemapper", "agx", "--exposure", "4"}), 0);
        QFile a(path("aces.exr")), b(path("agx.exr"));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        QVERIFY(a.readAll() == b.readAll());
    }

    void savedSettingsAreRendered()
    {
        // One triangle facing the camera, saved with exposure 4 in Lucent's editor extension.
        QVERIFY(writeTriangle("saved.gltf", R"("extensionsUsed": ["LUCENT_editor"],
            "extensions": {"LUCENT_editor": {"render": {"exposure": 4.0}}},)"));
        QCOMPARE(render("saved.png", {path("saved.gltf")}), 0);
        QCOMPARE(render("defaults.png", {path("saved.gltf"), "--default-settings"}), 0);
        QCOMPARE(render("overridden.png", {path("saved.gltf"), "--exposure", "1"}), 0);
        const Comparison saved = compare(path("defaults.png"), path("saved.png"));
        qInfo("saved exposure 4 against the defaults: %d of 14400 pixels brighter, mean green %.2f -> %.2f", saved.brighter,
              saved.meanA, saved.meanB);
        QVERIFY2(saved.brighter > 1000 && saved.darker == 0, "the file's exposure is used");
        // An option changes the saved value: exposure 1 again is the defaults' image.
        QCOMPARE(QImage(path("overridden.png")), QImage(path("defaults.png")));
    }

    void atmosphereIsThePathTracersSky()
    {
        // The path tracer's background with --atmosphere is the raster's atmosphere sky: its
        // pixels above the triangle agree within 8 levels (seen: within 3 away from the horizon,
        // 8 on it, where the map's 1.4-degree rows are coarser than the raster's table), where
        // the flat sky colour differs from it.
        QVERIFY(writeTriangle("triangle.gltf"));
        QCOMPARE(render("atmo-raster.png", {path("triangle.gltf"), "--atmosphere"}), 0);
        QCOMPARE(render("atmo-pt.png", {path("triangle.gltf"), "--atmosphere", "--method", "pt", "--spp", "4"}), 0);
        QCOMPARE(render("flat-pt.png", {path("triangle.gltf"), "--method", "pt", "--spp", "4"}), 0);
        const QImage raster(path("atmo-raster.png")), traced(path("atmo-pt.png")), flat(path("flat-pt.png"));
        int far = 0, agree = 0, flatDiffers = 0;
        for (int y = 0; y < 15; ++y) // the top rows: sky only
            for (int x = 0; x < raster.width(); ++x) {
                ++far;
                const QRgb a = raster.pixel(x, y), b = traced.pixel(x, y), c = flat.pixel(x, y);
                agree += std::abs(qRed(a) - qRed(b)) <= 8 && std::abs(qGreen(a) - qGreen(b)) <= 8 && std::abs(qBlue(a) - qBlue(b)) <= 8;
                flatDiffers += std::abs(qBlue(a) - qBlue(c)) > 4 || std::abs(qRed(a) - qRed(c)) > 4;
            }
        qInfo("--atmosphere, path traced against raster: %d of %d sky pixels within 8 levels; the flat sky differs on %d", agree,
              far, flatDiffers);
        QVERIFY(agree >= far * 98 / 100);
        QVERIFY(flatDiffers > far / 2);
    }

    void infoGpuListsEffectsAndPaths()
    {
        QProcess p;
        p.start(QStringLiteral(LUCENT_BINARY), {"info", "--gpu", "--json"});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
        QVERIFY(o["glVersion"].toString().startsWith("4."));
        QVERIFY(!o["glRenderer"].toString().isEmpty());
        QStringList effects, active;
        for (const QJsonValue& v : o["effects"].toArray())
            effects << v["id"].toString();
        for (const char* id : {"taa", "upscaler", "bloom", "ssao", "ssr", "volumetric", "atmosphere", "oit", "hiz culling"})
            QVERIFY2(effects.contains(id), id);
        for (const QJsonValue& v : o["optionalPaths"].toArray())
            if (v["state"].toString() == "active")
                active << v["id"].toString();
        QCOMPARE(o["activePaths"].toString(), active.join(", "));
        // The scene's saved settings, when one is given; a scene that cannot be read is exit 1.
        QCOMPARE(lucent({"info", "--gpu", path("missing.glb")}), 1);
        QCOMPARE(lucent({"info", "--gpu", "--verbose"}), 2);
    }

    void badValuesAreRefused()
    {
        for (const QStringList& bad : {QStringList{"--tonemapper", "filmic"}, QStringList{"--tonemapper"},
                                       QStringList{"--ssao-radius", "0"}, QStringList{"--ssao-radius", "-1"},
                                       QStringList{"--ssao-intensity", "5"}, QStringList{"--exposure", "0"},
                                       QStringList{"--exposure", "bright"}, QStringList{"--render-scale", "0.4"},
                                       QStringList{"--fog-density", "0"}, QStringList{"--bloom-strength", "-1"}}) {
            QByteArray err;
            QCOMPARE(lucent(QStringList{"render", "-o", path("bad.png")} + bad, &err), 2);
            QVERIFY2(err.contains(bad.front().toLatin1()), err.constData());
        }
        QVERIFY(!QFileInfo::exists(path("bad.png")));
    }
};

QTEST_GUILESS_MAIN(RenderEffectsCliTest)
#include "RenderEffectsCliTest.moc"
