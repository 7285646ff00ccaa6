// `lucent bench quality` as a user runs it: the reference cached between runs, every method
// measured, the JSON records read back through QualityJson, errors that behave as they must.
#include "../io/GltfWriterForTests.h"
#include "SceneSnapshot.h"
#include "document/DefaultScene.h"
#include "quality/QualityJson.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <set>

namespace {
struct Run
{
    int code = -1;
    QByteArray out, err;
};

Run runLucent(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(LUCENT_BINARY), args);
    p.waitForFinished(300000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

/// The "progress N/M ..." lines of a run's stderr, in order.
QStringList progressLines(const QByteArray& err)
{
    QStringList out;
    for (const QString& line : QString::fromLocal8Bit(err).split(QLatin1Char('\n')))
        if (line.startsWith(QLatin1String("progress ")))
            out << line;
    return out;
}

const lucent::QualityRecord* find(const std::vector<lucent::QualityRecord>& records, const char* method,
                                  const char* backend, int spp)
{
    for (const lucent::QualityRecord& r : records)
        if (r.method == method && r.backend == backend && r.spp == spp)
            return &r;
    return nullptr;
}
} // namespace

class QualityBenchTest : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    Run m_first, m_second;
    std::vector<lucent::QualityRecord> m_records, m_again;

    QStringList quickArgs(const QString& json) const
    {
        // A tiny image and a short reference: the bench's whole path in seconds on llvmpipe.
        return {"bench", "quality", "--quick", "--width", "64", "--height", "36", "--reference-spp", "64",
                "--cache", m_dir.filePath("cache"), "--json", json};
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        m_first = runLucent(quickArgs(m_dir.filePath("first.json")));
        QVERIFY2(m_first.code == 0, m_first.err.constData());
        // The second run also draws the error-against-time chart (offscreen when no display).
        m_second = runLucent(quickArgs(m_dir.filePath("second.json")) << "--chart" << m_dir.filePath("chart.png"));
        QVERIFY2(m_second.code == 0, m_second.err.constData());
        std::string error;
        QVERIFY2(lucent::QualityJson::read(m_dir.filePath("first.json").toStdString(), &m_records, &error), error.c_str());
        QVERIFY2(lucent::QualityJson::read(m_dir.filePath("second.json").toStdString(), &m_again, &error), error.c_str());
    }

    void recordsHaveEveryMethodAndField()
    {
        std::set<std::string> methods;
        for (const lucent::QualityRecord& r : m_records) {
            methods.insert(r.method);
            QCOMPARE(QString::fromStdString(r.scene), QStringLiteral("default"));
            QVERIFY(!r.setting.empty());
            QVERIFY(r.backend == "gpu" || r.backend == "cpu");
            QVERIFY2(r.seconds > 0.0 && std::isfinite(r.seconds), r.setting.c_str());
            QVERIFY(std::isfinite(r.rmse) && r.rmse > 0.0);
            QVERIFY(std::isfinite(r.relmse) && r.relmse > 0.0);
            QVERIFY(r.ssim > 0.0 && r.ssim < 1.0);
            QVERIFY(r.flip > 0.0 && r.flip < 1.0);
            QCOMPARE(r.spp > 0, r.method == "pt" || r.method == "pt-denoised");
        }
        QCOMPARE(methods, (std::set<std::string>{"raster", "vxgi", "pt", "pt-denoised"}));
        for (const char* backend : {"gpu", "cpu"})
            for (int spp : {1, 4})
                QVERIFY2(find(m_records, "pt", backend, spp), backend);
        QVERIFY(find(m_records, "pt-denoised", "gpu", 4));
        // The raster rows: direct, TAA, and TAA's upscaler from half scale, each its own image.
        std::set<std::string> rasterSettings;
        const lucent::QualityRecord* direct = nullptr;
        for (const lucent::QualityRecord& r : m_records)
            if (r.method == "raster") {
                rasterSettings.insert(r.setting);
                if (r.setting == "direct")
                    direct = &r;
            }
        QCOMPARE(rasterSettings, (std::set<std::string>{"direct", "taa", "taa, 1/2 scale"}));
        for (const lucent::QualityRecord& r : m_records)
            if (r.method == "raster" && r.setting != "direct")
                QVERIFY2(direct && r.rmse != direct->rmse, r.setting.c_str());
        // The table names every row too.
        QVERIFY(m_first.out.contains("grid 64"));
        QVERIFY(m_first.out.contains("pt-denoised"));
    }

    void pathTracingErrorFallsWithSamples()
    {
        // Seeded streams: the same numbers every run, so this cannot pass by luck. Four times
        // the samples should cut the relative MSE to about a quarter; half is a safe bound.
        for (const char* backend : {"gpu", "cpu"}) {
            const lucent::QualityRecord* one = find(m_records, "pt", backend, 1);
            const lucent::QualityRecord* four = find(m_records, "pt", backend, 4);
            QVERIFY(one && four);
            QVERIFY2(four->relmse < 0.5 * one->relmse, backend);
            QVERIFY2(four->rmse < one->rmse, backend);
        }
    }

    void rasterMissesTheIndirectLightPathTracingFinds()
    {
        // The default scene's raster image has direct light and a flat ambient term, no
        // bounced light: by FLIP it is further from the reference than 4 spp of path tracing,
        // by more than twice, at this size (0.316 against 0.111) and at 320x180 with a 1024 spp
        // reference (0.287 against 0.098). RMSE and relative MSE are not asserted: raster is the
        // worse at 64x36 (relMSE 0.084 against 0.071) but the better at 320x180 (0.076 against
        // 0.203), where 4 spp's per-pixel noise weighs more; nor SSIM (raster the better at both).
        const lucent::QualityRecord* raster = find(m_records, "raster", "gpu", 0);
        const lucent::QualityRecord* pt4 = find(m_records, "pt", "gpu", 4);
        QVERIFY(raster && pt4);
        QVERIFY(raster->flip > 2.0 * pt4->flip);
    }

    void secondRunReadsTheCachedReference()
    {
        QVERIFY(m_first.out.contains("reference: rendered"));
        QVERIFY(m_second.out.contains("reference: read from cache"));
        QCOMPARE(QDir(m_dir.filePath("cache")).entryList({"*.exr"}).size(), 1);
        QCOMPARE(QDir(m_dir.filePath("cache")).entryList({"*.tmp*"}).size(), 0);
        QCOMPARE(m_again.size(), m_records.size());
        for (std::size_t i = 0; i < m_records.size(); ++i) {
            lucent::QualityRecord a = m_records[i], b = m_again[i];
            a.seconds = b.seconds = 0.0; // only the times may differ
            QVERIFY2(a == b, (a.method + " " + a.setting + " " + a.backend).c_str());
        }
    }

    void chartIsDrawnFromTheRecords()
    {
        QVERIFY(m_second.out.contains("chart written to"));
        const QImage chart(m_dir.filePath("chart.png"));
        QCOMPARE(chart.size(), QSize(1200, 800));
        QVERIFY(!m_first.out.contains("chart written")); // only when asked
        QCOMPARE(runLucent({"bench", "quality", "--chart", m_dir.filePath("x.png"), "--chart-metric", "psnr"}).code, 2);
    }

    void anEditedTextureMissesTheCache()
    {
        // A .gltf whose texture is a file of its own: the main file and the geometry stay the
        // same when the texture is edited, and the reference must be rendered again.
        QTemporaryDir dir;
        const GltfBlob blob = triangleBlob();
        QFile bin(dir.filePath("tri.bin"));
        QVERIFY(bin.open(QIODevice::WriteOnly));
        bin.write(reinterpret_cast<const char*>(blob.bin.data()), qint64(blob.bin.size()));
        bin.close();
        QVERIFY(writeText(dir.filePath("tri.gltf"), triangleGltf("tri.bin", 36, "tex.png")));
        auto paint = [&](Qt::GlobalColor colour) {
            QImage texture(2, 2, QImage::Format_RGBA8888);
            texture.fill(colour);
            return texture.save(dir.filePath("tex.png"));
        };
        const QStringList args = {"bench", "quality", dir.filePath("tri.gltf"), "--quick", "--width", "24", "--height",
                                  "24", "--reference-spp", "4", "--cache", dir.filePath("cache")};
        QVERIFY(paint(Qt::red));
        Run r = runLucent(args);
        QVERIFY2(r.code == 0 && r.out.contains("reference: rendered"), r.err.constData());
        r = runLucent(args);
        QVERIFY2(r.code == 0 && r.out.contains("reference: read from cache"), r.err.constData());
        QVERIFY(paint(Qt::green));
        r = runLucent(args);
        QVERIFY2(r.code == 0 && r.out.contains("reference: rendered"), r.out.constData());
    }

    void jsonRoundTripsAndRejectsIncompleteRecords()
    {
        lucent::QualityRecord broken{"s.glb", "vxgi", "grid 64", "gpu", 1.5, 0, 0.25, std::nan(""), 0.5, 0.125};
        std::vector<lucent::QualityRecord> back;
        std::string error;
        QVERIFY2(lucent::QualityJson::fromJson(lucent::QualityJson::toJson({broken}), &back, &error), error.c_str());
        QCOMPARE(back.size(), std::size_t(1));
        QVERIFY(std::isnan(back[0].relmse)); // a NaN metric stays NaN, never a number
        back[0].relmse = broken.relmse = 0.0;
        QVERIFY(back[0] == broken);
        QVERIFY(!lucent::QualityJson::fromJson("{\"records\": [{\"scene\": \"a\"}]}", &back, &error));
        QVERIFY(back.empty() && !error.empty());
        QVERIFY(!lucent::QualityJson::fromJson("[]", &back, &error));
        QVERIFY(!lucent::QualityJson::read(m_dir.filePath("none.json").toStdString(), &back, &error));
        QVERIFY(error.find("none.json") != std::string::npos);
    }

    void progressLinesCountTheRows()
    {
        // One line before the reference, then one per row in the records' order, counting to
        // the number of records: what the editor's Charts dock shows as "row N of M".
        for (const Run* run : {&m_first, &m_second}) {
            const QStringList lines = progressLines(run->err);
            const int total = int(m_records.size());
            QCOMPARE(lines.size(), total + 1);
            QCOMPARE(lines.first(), QStringLiteral("progress 0/%1 reference %2")
                                        .arg(total)
                                        .arg(run == &m_first ? "rendering" : "cached"));
            for (int i = 0; i < total; ++i) {
                const lucent::QualityRecord& r = m_records[std::size_t(i)];
                QCOMPARE(lines[i + 1], QStringLiteral("progress %1/%2 %3 %4 %5")
                                           .arg(i + 1)
                                           .arg(total)
                                           .arg(QString::fromStdString(r.method), QString::fromStdString(r.setting),
                                                QString::fromStdString(r.backend)));
            }
        }
    }

    void namedCameraIsTheView()
    {
        // The default scene with a second camera looking from the side: named, the bench looks
        // through it (another reference, other errors); unnamed, through the first camera.
        lucent::Scene scene = lucent::makeDefaultScene();
        lucent::RenderCamera side;
        side.view = glm::lookAt(glm::vec3(6.0f, 1.0f, 0.5f), glm::vec3(0.0f, 0.6f, 0.0f), glm::vec3(0, 1, 0));
        side.yfov = 0.7f;
        lucent::SceneSnapshot::addViewCamera(scene, side, "Side");
        const QString glb = m_dir.filePath("two-cameras.glb");
        QCOMPARE(lucent::SceneSnapshot::write(scene, glb.toStdString()), std::string());
        const QString cache = m_dir.filePath("camera-cache");
        auto bench = [&](const QString& json, const QStringList& extra) {
            return runLucent(QStringList{"bench", "quality", glb, "--quick", "--width", "32", "--height", "18",
                                         "--reference-spp", "8", "--cpu-max-spp", "1", "--cache", cache, "--json",
                                         json} + extra);
        };
        const Run named = bench(m_dir.filePath("side.json"), {"--camera", "Side"});
        QVERIFY2(named.code == 0, named.err.constData());
        QVERIFY2(named.out.contains("camera: \"Side\""), named.out.constData());
        const Run first = bench(m_dir.filePath("first-camera.json"), {});
        QVERIFY2(first.code == 0, first.err.constData());
        QVERIFY(first.out.contains("camera: the scene's first camera"));
        QVERIFY(first.out.contains("reference: rendered")); // not the side view's reference
        QCOMPARE(QDir(cache).entryList({"*.exr"}).size(), 2);
        std::vector<lucent::QualityRecord> a, b;
        std::string error;
        QVERIFY2(lucent::QualityJson::read(m_dir.filePath("side.json").toStdString(), &a, &error), error.c_str());
        QVERIFY2(lucent::QualityJson::read(m_dir.filePath("first-camera.json").toStdString(), &b, &error), error.c_str());
        QCOMPARE(a.size(), b.size());
        QCOMPARE(QString::fromStdString(a[0].method), QStringLiteral("raster"));
        QVERIFY(a[0].rmse != b[0].rmse);
        QVERIFY(a[0].flip != b[0].flip);
    }

    void unknownCameraFailsClearly()
    {
        const Run r = runLucent({"bench", "quality", "--camera", "No Such Camera", "--json", m_dir.filePath("nocam.json"),
                                 "--cache", m_dir.filePath("cache")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no camera named \"No Such Camera\""), r.err.constData());
        QVERIFY2(!r.err.contains("progress"), r.err.constData()); // failed before rendering
        QVERIFY(!QFileInfo::exists(m_dir.filePath("nocam.json")));
        QCOMPARE(runLucent({"bench", "quality", "--camera"}).code, 2);
    }

    void badSceneFailsClearly()
    {
        const QString missing = m_dir.filePath("missing.glb");
        Run r = runLucent({"bench", "quality", missing, "--json", m_dir.filePath("bad.json"), "--cache", m_dir.filePath("cache")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("missing.glb"), r.err.constData());
        QVERIFY(!QFileInfo::exists(m_dir.filePath("bad.json")));
        QCOMPARE(runLucent({"bench", "quality", "--reference-spp", "0"}).code, 2);
    }
};

QTEST_GUILESS_MAIN(QualityBenchTest)
#include "QualityBenchTest.moc"
