// load -> save -> load gives the same document, for real scenes and generated files, in both
// .gltf and .glb; counts match known values; saves are atomic.
#include "GltfWriterForTests.h"
#include "document/SceneInfo.h"
#include "document/DefaultScene.h"
#include "io/GltfExporter.h"
#include "io/GltfImporter.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <filesystem>

using namespace lucent;

namespace {
QString scenePath(const char* rel) { return QStringLiteral(LUCENT_SCENES_DIR "/") + rel; }

void roundTrip(const Scene& original, const QString& outPath)
{
    std::string err = GltfExporter::save(original, outPath.toStdString());
    QVERIFY2(err.empty(), err.c_str());
    ImportResult again = GltfImporter::load(outPath.toStdString());
    QVERIFY2(again.ok, again.error.c_str());
    QVERIFY2(again.scene.equivalent(original),
             qPrintable("round trip changed the scene: " + outPath + ": " + QString::fromStdString(firstDifference(original, again.scene))));
    QCOMPARE(again.scene.worldTriangleCount(), original.worldTriangleCount());
}
} // namespace

class GltfRoundTripTest : public QObject
{
    Q_OBJECT
private slots:
    void sharedScenes_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<qint64>("triangles");
        QTest::addColumn<qint64>("textures");
        QTest::newRow("flight-helmet") << scenePath("flight-helmet/FlightHelmet.gltf") << qint64(94722) << qint64(15);
        QTest::newRow("sponza") << scenePath("sponza-dabrovic/sponza.gltf") << qint64(66454) << qint64(-1);
        QTest::newRow("cornell-box") << scenePath("cornell-box/CornellBox.glb") << qint64(36) << qint64(-1);
        QTest::newRow("fox (skin, 3 animations)") << scenePath("fox/Fox.glb") << qint64(576) << qint64(1);
        QTest::newRow("cesium-man (skin)") << scenePath("cesium-man/CesiumMan.glb") << qint64(4672) << qint64(1);
        QTest::newRow("iridescent-dish draco") << scenePath("iridescent-dish/IridescentDishWithOlives.draco.glb")
                                              << qint64(24448) << qint64(11);
    }

    void sharedScenes()
    {
        QFETCH(QString, file);
        QFETCH(qint64, triangles);
        QFETCH(qint64, textures);
        if (!QFileInfo::exists(file))
            QSKIP(qPrintable("shared scene not present: " + file));
        ImportResult r = GltfImporter::load(file.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QJsonObject info = sceneInfo(r.scene);
        QCOMPARE(info["triangles"].toInteger(), triangles);
        if (textures >= 0)
            QCOMPARE(info["textures"].toInteger(), textures);
        for (const Image& img : r.scene.images)
            QVERIFY2(img.pixels && img.pixels->width > 0, ("image not decoded: " + img.uri).c_str());
        QTemporaryDir dir;
        roundTrip(r.scene, dir.filePath("copy.gltf"));
        roundTrip(r.scene, dir.filePath("copy.glb"));
        // The .gltf copy wrote its images and buffer beside it and nowhere else.
        QVERIFY(QFileInfo::exists(dir.filePath("copy.bin")));
    }

    void cornellBoxKeepsEmissiveStrength()
    {
        QString file = scenePath("cornell-box/CornellBox.glb");
        if (!QFileInfo::exists(file))
            QSKIP("cornell-box not present");
        ImportResult r = GltfImporter::load(file.toStdString());
        QVERIFY(r.ok);
        bool found = false;
        for (const Material& m : r.scene.materials)
            found |= m.emissiveStrength == 100.0f;
        QVERIFY2(found, "KHR_materials_emissive_strength 100 was not read");
    }

    void defaultScene()
    {
        Scene s = makeDefaultScene();
        QVERIFY(s.worldTriangleCount() > 1000);
        QVERIFY(!s.lights.empty() && !s.cameras.empty() && !s.textures.empty());
        QTemporaryDir dir;
        roundTrip(s, dir.filePath("default.gltf"));
        roundTrip(s, dir.filePath("default.glb"));
    }

    void generatedLayouts()
    {
        // One quad in every index width, a strided interleaved view, normalized u16 UVs, a
        // strip, a fan, a non-indexed list, a matrix node and a child.
        std::string json = layoutsGltf();
        QTemporaryDir dir;
        QVERIFY(writeText(dir.filePath("layouts.gltf"), json));
        ImportResult r = GltfImporter::load(dir.filePath("layouts.gltf").toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        const Mesh& quad = r.scene.meshes[0];
        QCOMPARE(quad.primitives.size(), std::size_t(3));
        for (const Primitive& p : quad.primitives)
            QCOMPARE(p.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
        QCOMPARE(quad.primitives[0].normals[2], glm::vec3(0, 0, 1)); // read through the stride
        QCOMPARE(quad.primitives[0].texcoords0[2], glm::vec2(1, 1)); // normalized u16
        const Mesh& other = r.scene.meshes[1];
        QCOMPARE(other.primitives[0].triangleCount(), std::size_t(2)); // strip of 4 = 2 triangles
        QCOMPARE(other.primitives[1].triangleCount(), std::size_t(2)); // fan of 4 = 2 triangles
        QCOMPARE(other.primitives[2].triangleCount(), std::size_t(1)); // 4 vertices, non-indexed: 1
        QVERIFY(!other.primitives[2].normals.empty());                // generated when absent
        // Strip winding stays counter-clockwise: both triangles face +Z like the quad.
        const Primitive& st = other.primitives[0];
        for (std::size_t t = 0; t < 2; ++t) {
            glm::vec3 a = st.positions[st.indices[t * 3]], b = st.positions[st.indices[t * 3 + 1]],
                      c = st.positions[st.indices[t * 3 + 2]];
            QVERIFY(glm::cross(b - a, c - a).z > 0.0f);
        }
        const Node* parent = r.scene.node(r.scene.roots[0]);
        QCOMPARE(parent->transform.scale, glm::vec3(2.0f));
        QCOMPARE(parent->transform.translation, glm::vec3(1, 2, 3));
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(6 + 5));
        roundTrip(r.scene, dir.filePath("out.gltf"));
        roundTrip(r.scene, dir.filePath("out.glb"));
    }

    void failedSaveKeepsThePreviousFile()
    {
        QTemporaryDir dir;
        Scene s = makeDefaultScene();
        QString path = dir.filePath("scene.gltf");
        QVERIFY(GltfExporter::save(s, path.toStdString()).empty());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray before = f.readAll();
        f.close();
        // A directory where the .bin must go makes the save fail half way.
        QVERIFY(QDir(dir.path()).mkdir("blocked.bin"));
        QString blocked = dir.filePath("blocked.gltf");
        QVERIFY(QFile::copy(path, blocked));
        std::string err = GltfExporter::save(s, blocked.toStdString());
        QVERIFY(!err.empty());
        QFile g(blocked);
        QVERIFY(g.open(QIODevice::ReadOnly));
        QCOMPARE(g.readAll(), before);
        // No temporary files are left behind.
        for (const QString& name : QDir(dir.path()).entryList(QDir::Files | QDir::Hidden))
            QVERIFY2(!name.startsWith('.'), qPrintable("leftover temporary " + name));
    }

    void wrongExtensionIsAnError()
    {
        QTemporaryDir dir;
        std::string err = GltfExporter::save(makeDefaultScene(), dir.filePath("scene.txt").toStdString());
        QVERIFY(!err.empty());
        QVERIFY(!QFileInfo::exists(dir.filePath("scene.txt")));
    }
};

QTEST_GUILESS_MAIN(GltfRoundTripTest)
#include "GltfRoundTripTest.moc"
