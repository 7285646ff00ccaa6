// The headless subcommands as a user runs them: exit codes, JSON keys and known counts.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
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

Run lucent(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(LUCENT_BINARY), args);
    p.waitForFinished(300000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

QString scene(const char* rel) { return QStringLiteral(LUCENT_SCENES_DIR "/") + rel; }
} // namespace

class CliTest : public QObject
{
    Q_OBJECT
private slots:
    void infoJsonFlightHelmet()
    {
        QString f = scene("flight-helmet/FlightHelmet.gltf");
        if (!QFileInfo::exists(f))
            QSKIP("flight-helmet not present");
        Run r = lucent({"info", f, "--json"});
        QCOMPARE(r.code, 0);
        QJsonObject o = QJsonDocument::fromJson(r.out).object();
        for (const char* key : {"nodes", "meshes", "triangles", "materials", "textures", "cameras", "lights",
                                "animations", "extensionsUsed"})
            QVERIFY2(o.contains(key), key);
        QCOMPARE(o["triangles"].toInteger(), 94722);
        QCOMPARE(o["textures"].toInteger(), 15);
        QCOMPARE(o["materials"].toInteger(), 6);
    }

    void infoCountsInstancesInWorldSpace()
    {
        QString f = scene("cornell-box/CornellBox.glb");
        if (!QFileInfo::exists(f))
            QSKIP("cornell-box not present");
        Run r = lucent({"info", f, "--json"});
        QCOMPARE(r.code, 0);
        QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["triangles"].toInteger(), 36);
        QVERIFY(o["extensionsUsed"].toArray().contains("KHR_materials_emissive_strength"));
    }

    void infoErrorsGoToStderrWithExitOne()
    {
        QTemporaryDir dir;
        QString bad = dir.filePath("bad.gltf");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ not gltf");
        f.close();
        Run r = lucent({"info", bad, "--json"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.out.isEmpty());
        QVERIFY(r.err.contains("bad.gltf"));
        QCOMPARE(lucent({"info", dir.filePath("missing.glb")}).code, 1);
    }

    void benchLoadReportsTimeAndMemory()
    {
        Run r = lucent({"bench", "load", "--repeat", "2", "--json"}); // the built-in scene
        QCOMPARE(r.code, 0);
        QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["repeats"].toInt(), 2);
        QVERIFY(o["triangles"].toInteger() > 0);
        const double median = o["loadMsMedian"].toDouble(), fastest = o["loadMsMin"].toDouble();
        QVERIFY(fastest > 0.0 && fastest <= median);
        QVERIFY(o["importMsMedian"].toDouble() > 0.0 && o["buildMsMedian"].toDouble() >= 0.0);
        const qint64 before = o["rssBeforeBytes"].toInteger(), peak = o["peakRssBytes"].toInteger();
        QVERIFY2(before > 0 && peak >= before && o["peakRssAllRepeatsBytes"].toInteger() >= peak, r.out.constData());
        const qint64 decoded = o["decodedBytes"].toInteger();
        QVERIFY(o["geometryBytes"].toInteger() > 0 && o["pixelBytes"].toInteger() > 0);
        QCOMPARE(decoded, o["geometryBytes"].toInteger() + o["animationBytes"].toInteger() +
                              o["pixelBytes"].toInteger() + o["encodedImageBytes"].toInteger());
        QCOMPARE(o["imagesDecoded"].toInt(), o["images"].toInt());
        QVERIFY(o["renderSceneBytes"].toInteger() > 0);
        QVERIFY(qAbs(o["peakIncreaseOverDecoded"].toDouble() - double(peak - before) / double(decoded)) < 1e-9);
        const qint64 loaded = o["loadedRssBytes"].toInteger();
        QVERIFY2(loaded > 0 && loaded <= peak, r.out.constData());
        QVERIFY(qAbs(o["loadedIncreaseOverDecoded"].toDouble() - double(loaded - before) / double(decoded)) < 1e-9);

        Run text = lucent({"bench", "load"});
        QCOMPARE(text.code, 0);
        for (const char* field : {"load ms", "rss before MiB", "peak rss MiB", "loaded rss MiB", "decoded MiB", "peak increase/decoded"})
            QVERIFY2(text.out.contains(field), field);
        QCOMPARE(lucent({"bench", "load", "--repeat", "0"}).code, 2);
        QCOMPARE(lucent({"bench", "unpack"}).code, 2);
    }

    void renderDefaultSceneToPngAndExr()
    {
        QTemporaryDir dir;
        Run r = lucent({"render", "-o", dir.filePath("a.png"), "--width", "160", "--height", "90"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo(dir.filePath("a.png")).size() > 1000);
        QVERIFY(r.out.contains("a.png"));
        r = lucent({"render", "-o", dir.filePath("a.exr"), "--width", "64", "--height", "64"});
        QVERIFY2(r.code == 0, r.err.constData());
        QVERIFY(QFileInfo::exists(dir.filePath("a.exr")));
    }

    void benchBvhReportsEveryTree()
    {
        // The built-in scene: one BLAS per mesh in use, one TLAS leaf per instance, each tree
        // with its statistics; the BLAS triangles add up to the scene's (no mesh is instanced).
        Run r = lucent({"bench", "bvh", "--quality", "medium", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["quality"].toString(), QStringLiteral("medium"));
        const QJsonArray blas = o["blas"].toArray();
        QCOMPARE(qint64(blas.size()), o["blasCount"].toInteger());
        QVERIFY(blas.size() >= 5);
        qint64 triangles = 0;
        for (const QJsonValue& v : blas) {
            const QJsonObject b = v.toObject();
            QVERIFY(b["sah"].toDouble() > 0.0 && b["nodes"].toInteger() >= 1 && b["epo"].toDouble() >= 0.0);
            QVERIFY(b["bytesPerTriangle"].toDouble() > 0.0 && b["buildMs"].toDouble() >= 0.0);
            QCOMPARE(b["traversalStack"].toInt(), b["maxDepth"].toInt());
            triangles += b["triangles"].toInteger();
        }
        QCOMPARE(triangles, o["blasTriangles"].toInteger());
        Run load = lucent({"bench", "load", "--json"}); // the same scene's triangles, counted there
        QCOMPARE(triangles, QJsonDocument::fromJson(load.out).object()["triangles"].toInteger());
        QCOMPARE(o["tlas"].toObject()["instances"].toInteger(), qint64(blas.size()));
        QCOMPARE(lucent({"bench", "bvh", "--quality", "best"}).code, 2);
        Run text = lucent({"bench", "bvh"});
        QVERIFY(text.out.contains("SAH cost") && text.out.contains("C_t = 1"));
    }

    void benchRasterTimesEveryVariant()
    {
        // Tiny frames: what is checked is the report, not the speed (benchmarks hold no
        // timing goals in tests). Cached maps are not redrawn; the redrawn variant draws the
        // sun's map and the two point and spot lights' cubes every frame.
        Run r = lucent({"bench", "raster", "--frames", "3", "--width", "64", "--height", "36", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["frames"].toInt(), 3);
        const QJsonArray variants = o["variants"].toArray();
        QCOMPARE(variants.size(), 8);
        for (const QJsonValue& v : variants) {
            const QJsonObject x = v.toObject();
            QVERIFY2(x["medianMs"].toDouble() > 0.0 && x["minMs"].toDouble() <= x["medianMs"].toDouble(), r.out.constData());
        }
        QCOMPARE(variants[0].toObject()["ratioToDefault"].toDouble(), 1.0);
        QCOMPARE(variants[0].toObject()["shadowMapRendersPerFrame"].toDouble(), 0.0);
        QCOMPARE(variants[2].toObject()["shadowMapRendersPerFrame"].toDouble(), 3.0);
        // One draw per primitive makes no fewer calls than one per material (the built-in
        // scene has a material per primitive: as many); occlusion culling
        // leaves no more draws than the frustum alone.
        const QJsonObject batched = variants[0].toObject(), single = variants[5].toObject(), hiz = variants[6].toObject();
        QVERIFY(single["variant"].toString().contains("no multi-draw"));
        QVERIFY(hiz["variant"].toString().contains("occlusion"));
        QVERIFY(single["drawCallsPerFrame"].toDouble() >= batched["drawCallsPerFrame"].toDouble());
        QCOMPARE(single["drawnPrimitivesPerFrame"].toDouble(), batched["drawnPrimitivesPerFrame"].toDouble());
        QVERIFY(hiz["drawnPrimitivesPerFrame"].toDouble() <= batched["drawnPrimitivesPerFrame"].toDouble());
        // Whole batches instead of draw counts: the same draws and calls (only the GPU's work differs).
        const QJsonObject whole = variants[7].toObject();
        QVERIFY(whole["variant"].toString().contains("no draw counts"));
        QCOMPARE(whole["drawnPrimitivesPerFrame"].toDouble(), hiz["drawnPrimitivesPerFrame"].toDouble());
        QCOMPARE(whole["drawCallsPerFrame"].toDouble(), hiz["drawCallsPerFrame"].toDouble());
        QVERIFY(batched["drawnPrimitivesPerFrame"].toDouble() > 0.0);
        QCOMPARE(lucent({"bench", "raster", "--frames", "0"}).code, 2);
        QCOMPARE(lucent({"bench", "raster", "--width", "9000"}).code, 2);
    }

    void benchFrameTimesEveryPass()
    {
        // The report, not the speed: the default scene at a small size. Passes run to their ends
        // one by one lie inside their frame's wall time: on one clock exactly, by their timer
        // queries within 2% + 0.25 ms (two clocks). Pipelined, llvmpipe's queries of one pass
        // and the next can overlap (their sum seen 5% over the frame's wall time on a loaded
        // machine): there the sum is held to 1.5 x the wall time + 2 ms.
        QTemporaryDir dir;
        const QString json = dir.filePath("frame.json");
        Run r = lucent({"bench", "frame", "--size", "96x54", "--frames", "4", "--warmup", "1", "--bloom", "--json", json});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("gbuffer") && r.out.contains("GL: "), r.out.constData());
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(o["width"].toInt(), 96);
        QCOMPARE(o["frames"].toInt(), 4);
        QVERIFY(!o["glRenderer"].toString().isEmpty());
        QStringList names;
        for (const QJsonValue& v : o["passes"].toArray()) {
            const QJsonObject p = v.toObject();
            names << p["name"].toString();
            for (const char* key : {"gpuMedianMs", "gpuMinMs", "finishedMedianMs", "finishedMinMs", "gpuShare"}) {
                const double x = p[key].toDouble(-1.0);
                QVERIFY2(std::isfinite(x) && x >= 0.0, qPrintable(names.last() + " " + key));
            }
            QVERIFY(p["gpuMinMs"].toDouble() <= p["gpuMedianMs"].toDouble());
            QCOMPARE(p["runs"].toInt(), 4);
        }
        for (const char* pass : {"cull", "gbuffer", "lighting", "forward", "bloom", "tonemap", "overlay"})
            QVERIFY2(names.contains(pass), qPrintable(names.join(' ')));
        // The shadow maps are drawn once, in the warm-up, and named as cached.
        QVERIFY(o["cachedPasses"].toArray().contains(QJsonValue("shadows")));
        const QJsonArray frames = o["perFrame"].toArray();
        QCOMPARE(frames.size(), 4);
        for (const QJsonValue& v : frames) {
            const QJsonObject fr = v.toObject();
            QVERIFY2(fr["gpuSumMs"].toDouble() <= fr["wallMs"].toDouble() * 1.5 + 2.0, qPrintable(QJsonDocument(fr).toJson()));
            QVERIFY2(fr["finishedGpuSumMs"].toDouble() <= fr["finishedWallMs"].toDouble() * 1.02 + 0.25,
                     qPrintable(QJsonDocument(fr).toJson()));
            QVERIFY2(fr["finishedSumMs"].toDouble() <= fr["finishedWallMs"].toDouble() + 1e-3, qPrintable(QJsonDocument(fr).toJson()));
            QVERIFY(fr["cpuMs"].toDouble() <= fr["wallMs"].toDouble());
        }
        QCOMPARE(lucent({"bench", "frame", "--size", "96"}).code, 2);
        QCOMPARE(lucent({"bench", "frame", "--shadows", "maybe"}).code, 2);
        QCOMPARE(lucent({"bench", "frame", "--frames", "0"}).code, 2);
    }

    void benchStabilityRunsACaseAndWritesItsReport()
    {
        // The whole suite is test_stability's; here the command: its list, one fast case with its
        // JSON, Markdown and images, and refusals.
        Run list = lucent({"bench", "stability", "--list"});
        QCOMPARE(list.code, 0);
        QCOMPARE(list.out.trimmed().split('\n').size(), 11);
        QVERIFY(list.out.contains("inverted-hull-outline\n"));
        QVERIFY(list.out.contains("thin-wall-leak\n"));
        QTemporaryDir dir;
        const QString json = dir.filePath("s.json"), md = dir.filePath("s.md"), images = dir.filePath("images");
        Run r = lucent({"bench", "stability", "--case", "empty-scene", "--json", json, "--markdown", md, "--images", images});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.contains("1 cases in") && r.out.contains("0 bounds fail"), r.out.constData());
        QFile f(json);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonArray cases = QJsonDocument::fromJson(f.readAll()).object()["cases"].toArray();
        QCOMPARE(cases.size(), 1);
        const QJsonObject c = cases[0].toObject();
        QCOMPARE(c["id"].toString(), QStringLiteral("empty-scene"));
        const QJsonArray measures = c["measures"].toArray();
        QCOMPARE(measures.size(), 10); // five methods, two quantities each
        for (const QJsonValue& m : measures)
            QVERIFY(m.toObject()["holds"].toBool() && m.toObject()["bounded"].toBool());
        QFile report(md);
        QVERIFY(report.open(QIODevice::ReadOnly));
        QVERIFY(report.readAll().contains("## empty-scene\n"));
        // An image per render: the 64 spp reference and five methods.
        QCOMPARE(QDir(images).entryList({"empty-scene-*.png"}, QDir::Files).size(), 6);
        QCOMPARE(lucent({"bench", "stability", "--case", "no-such-case"}).code, 2);
        QCOMPARE(lucent({"bench", "stability", "--markdown"}).code, 2);
    }

    void editorWithoutADisplaySaysWhatToDo()
    {
        // Not Qt's plugin abort: a clear message naming the headless command, exit status 2.
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            env.remove(name);
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(LUCENT_BINARY), {});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 2);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("no display") && err.contains("lucent render"), err.constData());
    }

    void renderRejectsBadArguments()
    {
        QTemporaryDir dir;
        QCOMPARE(lucent({"render"}).code, 2); // no -o
        QCOMPARE(lucent({"render", "-o", dir.filePath("x.png"), "--width", "abc"}).code, 2);
        Run r = lucent({"render", "-o", dir.filePath("x.png"), "--camera", "No such camera", "--width", "32", "--height", "32"});
        QCOMPARE(r.code, 1);
        QVERIFY(r.err.contains("No such camera"));
        QVERIFY(!QFileInfo::exists(dir.filePath("x.png")));
    }

    /// An environment map that is not there is an error (exit 1, no image), and the
    /// environment's strength and rotation must be numbers.
    void renderEnvironmentErrors()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath("env.png");
        Run r = lucent({"render", "--method", "pt", "--spp", "1", "--width", "8", "--height", "8", "--environment",
                        dir.filePath("missing.hdr"), "-o", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("missing.hdr: no such file"), r.err.constData());
        QVERIFY(!QFileInfo::exists(out));
        QCOMPARE(lucent({"render", "-o", out, "--environment", "1,2"}).code, 2);
        QCOMPARE(lucent({"render", "-o", out, "--environment", "1,-2,3"}).code, 2);
        QCOMPARE(lucent({"render", "-o", out, "--environment-strength", "-1"}).code, 2);
        QCOMPARE(lucent({"render", "-o", out, "--environment-rotation", "left"}).code, 2);
        QVERIFY(!QFileInfo::exists(out));
    }
};

QTEST_GUILESS_MAIN(CliTest)
#include "CliTest.moc"
