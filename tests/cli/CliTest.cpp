// The headless subcommands as a user runs them: exit codes, JSON keys and known counts.
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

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
};

QTEST_GUILESS_MAIN(CliTest)
#include "CliTest.moc"
