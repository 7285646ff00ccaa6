// OIDN's two routes without OIDN installed: the oidnDenoise tool through fake shell scripts on a
// PATH set in this process (PFM files really written, the process really spawned, its output
// really read), and the library through stand-ins built with the OIDN 1 and OIDN 2 function names
// (really dlopen'ed and resolved). The Denoiser front picks OIDN when found and falls back to the
// edge-avoiding filter, with a message, whenever OIDN fails.
#include "DenoiserTestImages.h"
#include "FakeOidnTool.h"
#include "denoise/Denoiser.h"
#include "denoise/OidnExecutable.h"
#include "denoise/OidnLibrary.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <dlfcn.h>

#include <cmath>
#include <limits>

using namespace lucent;
using namespace lucent::test;

namespace {

/// Puts `dir` first on PATH for the lifetime of the object.
class PathPrefix
{
public:
    explicit PathPrefix(const QString& dir, bool keepRest = true) : m_old(qgetenv("PATH"))
    {
        qputenv("PATH", keepRest ? dir.toUtf8() + ":" + m_old : dir.toUtf8());
    }
    ~PathPrefix() { qputenv("PATH", m_old); }

private:
    QByteArray m_old;
};

DenoiserSettings toolOnly()
{
    DenoiserSettings s;
    s.oidn.useLibrary = false;
    s.oidn.executableTimeoutSeconds = 20.0;
    return s;
}

QString readText(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

const char* fakeLastCall(const char* library)
{
    void* handle = dlopen(library, RTLD_NOW | RTLD_NOLOAD);
    if (!handle)
        return "not loaded";
    auto fn = reinterpret_cast<const char* (*)()>(dlsym(handle, "fakeOidnLastCall"));
    const char* call = fn ? fn() : "no fakeOidnLastCall";
    dlclose(handle); // drops only the reference RTLD_NOLOAD took
    return call;
}

} // namespace

class OidnDenoiserTest : public QObject
{
    Q_OBJECT

private slots:
    void findsToolInPath();
    void toolRoundTrip();
    void frontUsesTool();
    void frontFallsBackWhenToolFails_data();
    void frontFallsBackWhenToolFails();
    void libraryOidn2();
    void libraryOidn1();
    void libraryFailureFallsBack();
    void missingLibrary();
    void nothingAvailable();
    void dropsMismatchedGuides();
};

void OidnDenoiserTest::findsToolInPath()
{
    QTemporaryDir a, b, c;
    // a: a non-executable file of that name; b: a folder of that name; c: the real thing.
    QFile plain(a.filePath("oidnDenoise"));
    QVERIFY(plain.open(QIODevice::WriteOnly));
    plain.close();
    QVERIFY(QDir(b.path()).mkdir("oidnDenoise"));
    writeFakeOidnTool(c.path(), kCopyAction);
    const std::string path = (a.path() + "::" + b.path() + ":" + c.path()).toStdString();
    QCOMPARE(OidnExecutable::findInPath("oidnDenoise", path), c.filePath("oidnDenoise").toStdString());
    QCOMPARE(OidnExecutable::findInPath("oidnDenoise", a.path().toStdString()), std::string());
    QCOMPARE(OidnExecutable::findInPath("oidnDenoise", ""), std::string());
    QCOMPARE(OidnExecutable::findInPath("oidnDenoise", (":" + c.path() + ":").toStdString()),
             c.filePath("oidnDenoise").toStdString());
    const PathPrefix prefix(c.path());
    QCOMPARE(OidnExecutable().program(), c.filePath("oidnDenoise").toStdString());
}

void OidnDenoiserTest::toolRoundTrip()
{
    QTemporaryDir dir;
    writeFakeOidnTool(dir.path(), kCopyAction);
    const PathPrefix prefix(dir.path());
    const OidnExecutable tool;
    QVERIFY(tool.available());
    // A TMPDIR of the test's own, to see that the tool's working folders are removed.
    QTemporaryDir tmp;
    const QByteArray oldTmp = qgetenv("TMPDIR");
    qputenv("TMPDIR", tmp.path().toUtf8());

    const DenoiseScene s = twoSurfaces(40, 30, 4);
    DenoiseImage colour = gaussianNoise(s, 0.3f, 11);
    colour.set(3, 7, glm::vec3(std::numeric_limits<float>::quiet_NaN(), -1.0f, 2.0f));
    const DenoiseImage out = tool.denoise(colour, s.albedo, s.normal);
    // The copy came back through a PFM written and read by Lucent: exactly the sanitised input.
    QVERIFY(out.rgb == sanitizedColour(colour).rgb);
    const QString args = readText(dir.filePath("args.txt"));
    QVERIFY2(args.contains("--hdr ") && args.contains("--alb ") && args.contains("--nrm ") && args.contains("-o "),
             qPrintable(args));

    // Without albedo OIDN cannot take normals either.
    tool.denoise(colour, DenoiseImage(), s.normal);
    const QString noAlbedo = readText(dir.filePath("args.txt"));
    QVERIFY2(!noAlbedo.contains("--alb") && !noAlbedo.contains("--nrm"), qPrintable(noAlbedo));
    if (oldTmp.isNull())
        qunsetenv("TMPDIR");
    else
        qputenv("TMPDIR", oldTmp);
    QVERIFY(QDir(tmp.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty());
}

void OidnDenoiserTest::frontUsesTool()
{
    QTemporaryDir dir;
    writeFakeOidnTool(dir.path(), kCopyAction);
    const PathPrefix prefix(dir.path());
    Denoiser denoiser(toolOnly());
    QVERIFY(denoiser.oidnAvailable());
    QCOMPARE(denoiser.description(), "OIDN tool " + dir.filePath("oidnDenoise").toStdString());
    const DenoiseScene s = twoSurfaces(32, 24, 2);
    const DenoiseImage colour = gaussianNoise(s, 0.3f, 12);
    const DenoiseResult r = denoiser.denoise(colour, s.albedo, s.normal);
    QCOMPARE(r.method, denoiser.description());
    QCOMPARE(r.message, std::string());
    QVERIFY(r.image.rgb == colour.rgb);
}

void OidnDenoiserTest::frontFallsBackWhenToolFails_data()
{
    QTest::addColumn<QString>("action");
    QTest::addColumn<QString>("expected");
    QTest::newRow("exit code") << kFailAction << "this CPU is not supported";
    QTest::newRow("garbage output") << kGarbageAction << "not a PFM file";
    QTest::newRow("no output") << "true" << "cannot open";
    QTest::newRow("hangs") << kHangAction << "stopped";
}

void OidnDenoiserTest::frontFallsBackWhenToolFails()
{
    QFETCH(QString, action);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    writeFakeOidnTool(dir.path(), action);
    const PathPrefix prefix(dir.path());
    DenoiserSettings settings = toolOnly();
    settings.oidn.executableTimeoutSeconds = 1.0;
    Denoiser denoiser(settings);
    QVERIFY(denoiser.oidnAvailable());
    const DenoiseScene s = twoSurfaces(48, 32, 4);
    const DenoiseImage colour = monteCarloNoise(s, 4, 13);
    QElapsedTimer timer;
    timer.start();
    const DenoiseResult r = denoiser.denoise(colour, s.albedo, s.normal);
    QVERIFY(timer.elapsed() < 10000);
    qInfo("%s", r.message.c_str());
    QVERIFY2(QString::fromStdString(r.message).contains(expected), r.message.c_str());
    QCOMPARE(r.method, std::string("edge-avoiding à-trous filter"));
    QVERIFY(r.image.rgb == EdgeAvoidingDenoiser().denoise(colour, s.albedo, s.normal).rgb);
}

void OidnDenoiserTest::libraryOidn2()
{
    OidnLibrary library({"/no/such/libOpenImageDenoise.so.2", LUCENT_FAKE_OIDN2});
    QVERIFY2(library.available(), library.description().c_str());
    QVERIFY2(library.description().find("OIDN 2.3.1, buffers") != std::string::npos, library.description().c_str());
    const DenoiseScene s = twoSurfaces(20, 10, 2);
    const DenoiseImage colour = gaussianNoise(s, 0.3f, 14);
    QVERIFY(library.denoise(colour, s.albedo, s.normal).rgb == colour.rgb);
    QCOMPARE(QString(fakeLastCall(LUCENT_FAKE_OIDN2)), QString("api2 images=albedo,color,normal,output, hdr=1 size=20x10"));
    library.denoise(colour, DenoiseImage(), s.normal);
    QCOMPARE(QString(fakeLastCall(LUCENT_FAKE_OIDN2)), QString("api2 images=color,output, hdr=1 size=20x10"));
}

void OidnDenoiserTest::libraryOidn1()
{
    OidnLibrary library({LUCENT_FAKE_OIDN1});
    QVERIFY2(library.available(), library.description().c_str());
    QVERIFY2(library.description().find("OIDN 1.4.2, shared images") != std::string::npos, library.description().c_str());
    const DenoiseScene s = twoSurfaces(16, 12, 2);
    const DenoiseImage colour = gaussianNoise(s, 0.3f, 15);
    QVERIFY(library.denoise(colour, s.albedo, s.normal).rgb == colour.rgb);
    QCOMPARE(QString(fakeLastCall(LUCENT_FAKE_OIDN1)), QString("api1 images=albedo,color,normal,output, hdr=1 size=16x12"));
}

void OidnDenoiserTest::libraryFailureFallsBack()
{
    DenoiserSettings settings;
    settings.oidn.libraryNames = {LUCENT_FAKE_OIDN2};
    settings.oidn.useExecutable = false;
    Denoiser denoiser(settings);
    QVERIFY(denoiser.oidnAvailable());
    QVERIFY2(denoiser.description().rfind("OIDN library ", 0) == 0, denoiser.description().c_str());
    const DenoiseScene s = twoSurfaces(24, 16, 2);
    const DenoiseImage colour = gaussianNoise(s, 0.3f, 16);
    qputenv("FAKE_OIDN_FAIL", "1");
    const DenoiseResult failed = denoiser.denoise(colour, s.albedo, s.normal);
    qunsetenv("FAKE_OIDN_FAIL");
    QVERIFY2(failed.message.find("OIDN execute: fake failure") != std::string::npos, failed.message.c_str());
    QCOMPARE(failed.method, std::string("edge-avoiding à-trous filter"));
    QVERIFY(failed.image.rgb == EdgeAvoidingDenoiser().denoise(colour, s.albedo, s.normal).rgb);
    // The device is fine afterwards: the next call goes through OIDN again.
    const DenoiseResult ok = denoiser.denoise(colour, s.albedo, s.normal);
    QCOMPARE(ok.message, std::string());
    QVERIFY(ok.image.rgb == colour.rgb);
}

void OidnDenoiserTest::missingLibrary()
{
    const OidnLibrary none({"/no/such/libOpenImageDenoise.so.2"});
    QVERIFY(!none.available());
    QVERIFY2(none.description().rfind("OIDN library not found", 0) == 0, none.description().c_str());
    // A library that loads but is not OIDN.
    const OidnLibrary notOidn({"libm.so.6"});
    QVERIFY(!notOidn.available());
    QVERIFY2(notOidn.description().find("no oidnNewDevice") != std::string::npos, notOidn.description().c_str());
}

void OidnDenoiserTest::nothingAvailable()
{
    QTemporaryDir empty;
    const PathPrefix onlyEmpty(empty.path(), false);
    DenoiserSettings settings;
    settings.choice = DenoiserChoice::Oidn;
    settings.oidn.libraryNames = {"/no/such/libOpenImageDenoise.so"};
    Denoiser denoiser(settings);
    QVERIFY(!denoiser.oidnAvailable());
    QVERIFY2(denoiser.description().rfind("edge-avoiding à-trous filter (OIDN unavailable", 0) == 0,
             denoiser.description().c_str());
    const DenoiseScene s = twoSurfaces(24, 16, 2);
    const DenoiseImage colour = gaussianNoise(s, 0.3f, 17);
    const DenoiseResult r = denoiser.denoise(colour, s.albedo, s.normal);
    QVERIFY2(r.message.find("oidnDenoise not on PATH") != std::string::npos, r.message.c_str());
    QVERIFY(r.image.rgb == EdgeAvoidingDenoiser().denoise(colour, s.albedo, s.normal).rgb);

    DenoiserSettings builtIn;
    builtIn.choice = DenoiserChoice::EdgeAvoiding;
    QCOMPARE(Denoiser(builtIn).description(), std::string("edge-avoiding à-trous filter"));
    QCOMPARE(Denoiser(builtIn).denoise(colour, s.albedo, s.normal).message, std::string());
}

void OidnDenoiserTest::dropsMismatchedGuides()
{
    DenoiserSettings builtIn;
    builtIn.choice = DenoiserChoice::EdgeAvoiding;
    Denoiser denoiser(builtIn);
    const DenoiseScene s = twoSurfaces(24, 16, 2);
    const DenoiseImage colour = gaussianNoise(s, 0.3f, 18);
    const DenoiseResult r = denoiser.denoise(colour, DenoiseImage(5, 5), s.normal);
    QVERIFY2(r.message.find("albedo guide does not match") != std::string::npos, r.message.c_str());
    QVERIFY(r.image.rgb == EdgeAvoidingDenoiser().denoise(colour, DenoiseImage(), s.normal).rgb);
    DenoiseImage broken = colour;
    broken.rgb.resize(7);
    const DenoiseResult b = denoiser.denoise(broken, s.albedo, s.normal);
    QCOMPARE(b.method, std::string("none"));
    QVERIFY(!b.message.empty());
}

QTEST_GUILESS_MAIN(OidnDenoiserTest)
#include "OidnDenoiserTest.moc"
