// The #include resolver and error mapping, and every shipped shader validated offline with
// glslangValidator after flattening through our resolver (no GL context needed).
#include "ShaderRoot.h"
#include "gl/ShaderSource.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>

using namespace lucent;

namespace {
void write(const QString& path, const std::string& text)
{
    std::ofstream(path.toStdString()) << text;
}
} // namespace

class ShaderSourceTest : public QObject
{
    Q_OBJECT
private slots:
    void includesResolveOnceWithLineMapping()
    {
        QTemporaryDir dir;
        QDir(dir.path()).mkdir("lib");
        write(dir.filePath("main.frag"), "#version 450 core\n#include \"lib/a.glsl\"\n#include \"lib/a.glsl\"\nvoid main() {}\n");
        write(dir.filePath("lib/a.glsl"), "// a\n#include \"b.glsl\"\nfloat a() { return b(); }\n");
        write(dir.filePath("lib/b.glsl"), "float b() { return 1.0; }\n");
        gl::ShaderSource s = gl::ShaderSource::load(dir.path().toStdString(), "main.frag");
        QCOMPARE(s.files().size(), std::size_t(3));
        QCOMPARE(QString::fromStdString(s.text()).count("float b()"), 1);
        QVERIFY(s.text().rfind("#version 450 core\n", 0) == 0);
        // A Mesa-style error in source string 2 (b.glsl) maps back to its file name.
        std::string log = s.describeLog("2:1(7): error: syntax error\n");
        QVERIFY2(log.find("b.glsl:1:7: error") != std::string::npos, log.c_str());
        log = s.describeLog("1(3) : error C0000: syntax error\n");
        QVERIFY2(log.find("a.glsl:3:") != std::string::npos, log.c_str());
    }

    void missingIncludeNamesFileAndLine()
    {
        QTemporaryDir dir;
        write(dir.filePath("x.vert"), "#version 450 core\n\n#include \"nope.glsl\"\n");
        try {
            gl::ShaderSource::load(dir.path().toStdString(), "x.vert");
            QFAIL("no error for a missing include");
        } catch (const gl::ShaderError& e) {
            QVERIFY2(std::string(e.what()).find("x.vert:3") != std::string::npos, e.what());
        }
    }

    void everyShaderValidates_data()
    {
        QTest::addColumn<QString>("file");
        QDir root(QString::fromStdString(findShaderRoot().string()));
        for (const QString& f : root.entryList({"*.vert", "*.frag", "*.comp"}, QDir::Files))
            QTest::newRow(qPrintable(f)) << f;
    }

    void everyShaderValidates()
    {
        QFETCH(QString, file);
        QString validator = QStringLiteral(LUCENT_GLSLANG);
        if (validator.isEmpty() || validator.endsWith("NOTFOUND"))
            QSKIP("glslangValidator not installed");
        gl::ShaderSource s = gl::ShaderSource::load(findShaderRoot(), file.toStdString());
        QTemporaryDir dir;
        QString flat = dir.filePath("flat." + QFileInfo(file).suffix());
        write(flat, s.text());
        QProcess p;
        p.start(validator, {flat});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, qPrintable(QString::fromStdString(s.describeLog(p.readAllStandardOutput().toStdString()))));
    }
};

QTEST_GUILESS_MAIN(ShaderSourceTest)
#include "ShaderSourceTest.moc"
