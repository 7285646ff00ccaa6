// Every file in tests/data/malformed/ goes through SceneImporter::load and must give the outcome
// tests/data/malformed/expectations.txt names for it: a refusal whose error contains a given
// text (naming the broken JSON element where there is one), or a load with a warning containing
// a given text and a given number of triangles ("-" for a load tinygltf accepts without a word,
// such as a negative optional offset it reads as absent). A file without a line there fails the
// test, so a new corpus file (a fuzzer find, say) must state what it expects.
#include "io/SceneImporter.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <map>

using namespace lucent;

namespace {

struct Expectation
{
    bool loads = false;      ///< false: ok == false with an error
    int triangles = -1;      ///< world triangles when it loads
    std::string text;        ///< must appear in the error, or in one warning when it loads ("-": none needed)
};

QString corpusDir()
{
    return QStringLiteral(LUCENT_TEST_DATA_DIR "/malformed");
}

/// Lines "FILE error TEXT" or "FILE loads TRIANGLES TEXT"; '#' starts a comment line.
std::map<QString, Expectation> readExpectations(QString* problem)
{
    std::map<QString, Expectation> table;
    QFile f(corpusDir() + "/expectations.txt");
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        *problem = "cannot read " + f.fileName();
        return table;
    }
    int lineNumber = 0;
    while (!f.atEnd()) {
        ++lineNumber;
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        QStringList parts = line.split(' ', Qt::SkipEmptyParts);
        Expectation e;
        bool numberOk = true;
        if (parts.size() >= 3 && parts[1] == "error") {
            e.text = parts.mid(2).join(' ').toStdString();
        } else if (parts.size() >= 4 && parts[1] == "loads") {
            e.loads = true;
            e.triangles = parts[2].toInt(&numberOk);
            e.text = parts.mid(3).join(' ').toStdString();
        } else {
            numberOk = false;
        }
        if (!numberOk || table.count(parts[0])) {
            *problem = QString("expectations.txt line %1 is malformed or repeats a file").arg(lineNumber);
            return {};
        }
        table[parts[0]] = e;
    }
    return table;
}

QStringList corpusFiles()
{
    return QDir(corpusDir()).entryList({"*.gltf", "*.glb"}, QDir::Files, QDir::Name);
}

std::string describe(const ImportResult& r)
{
    std::string s = r.ok ? "loaded" : "refused: " + r.error;
    for (const std::string& w : r.warnings)
        s += "\n  warning: " + w;
    return s;
}

} // namespace

class MalformedCorpusTest : public QObject
{
    Q_OBJECT

private slots:
    void everyFileHasAnExpectation()
    {
        QString problem;
        const auto table = readExpectations(&problem);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        const QStringList files = corpusFiles();
        QVERIFY2(files.size() >= 20, "the corpus is missing");
        for (const QString& file : files)
            QVERIFY2(table.count(file), qPrintable(file + " has no line in expectations.txt"));
        for (const auto& [file, e] : table)
            QVERIFY2(files.contains(file), qPrintable("expectations.txt names a missing file " + file));
    }

    void loadGivesTheExpectedOutcome_data()
    {
        QTest::addColumn<QString>("file");
        for (const QString& file : corpusFiles())
            QTest::newRow(qPrintable(file)) << file;
    }

    void loadGivesTheExpectedOutcome()
    {
        QFETCH(QString, file);
        QString problem;
        const auto table = readExpectations(&problem);
        if (!table.count(file))
            QSKIP("no expectation (everyFileHasAnExpectation fails for it)");
        const Expectation& e = table.at(file);
        const ImportResult r = SceneImporter::load((corpusDir() + "/" + file).toStdString());
        const std::string got = describe(r);
        if (!e.loads) {
            QVERIFY2(!r.ok, got.c_str());
            QVERIFY2(!r.error.empty(), got.c_str());
            QVERIFY2(r.error.find(e.text) != std::string::npos, got.c_str());
            return;
        }
        QVERIFY2(r.ok, got.c_str());
        bool warned = e.text == "-";
        for (const std::string& w : r.warnings)
            warned |= w.find(e.text) != std::string::npos;
        QVERIFY2(warned, got.c_str());
        QVERIFY2(r.scene.worldTriangleCount() == std::size_t(e.triangles),
                 (got + "\n  triangles: " + std::to_string(r.scene.worldTriangleCount())).c_str());
    }
};

QTEST_GUILESS_MAIN(MalformedCorpusTest)
#include "MalformedCorpusTest.moc"
