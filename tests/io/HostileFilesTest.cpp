// Broken and hostile files give a clear error or a warning, never a crash, and never a read
// outside the scene's folder.
#include "GltfWriterForTests.h"
#include "io/GltfImporter.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

using namespace lucent;

class HostileFilesTest : public QObject
{
    Q_OBJECT
    QTemporaryDir m_outside; // plays the role of files a scene must not reach

private slots:
    void initTestCase()
    {
        QVERIFY(QDir(m_outside.path()).mkdir("scene"));
        QFile secret(m_outside.filePath("secret.bin"));
        QVERIFY(secret.open(QIODevice::WriteOnly));
        GltfBlob b = triangleBlob();
        secret.write(reinterpret_cast<const char*>(b.bin.data()), qint64(b.bin.size()));
    }

    void garbageIsAClearError()
    {
        QString p = m_outside.filePath("scene/garbage.gltf");
        QVERIFY(writeText(p, "this is not json {"));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY(!r.ok);
        QVERIFY(!r.error.empty());
        QVERIFY(r.error.find("garbage.gltf") != std::string::npos);
    }

    void emptyAndTruncatedFiles()
    {
        QString empty = m_outside.filePath("scene/empty.glb");
        QVERIFY(writeText(empty, ""));
        QVERIFY(!GltfImporter::load(empty.toStdString()).ok);
        QString trunc = m_outside.filePath("scene/trunc.glb");
        QVERIFY(writeText(trunc, std::string("glTF\x02\0\0\0\xff\xff\0\0", 12)));
        QVERIFY(!GltfImporter::load(trunc.toStdString()).ok);
        QVERIFY(!GltfImporter::load(m_outside.filePath("scene/missing.gltf").toStdString()).ok);
    }

    void parentDirectoryUriIsRefused()
    {
        QString p = m_outside.filePath("scene/escape.gltf");
        QVERIFY(writeText(p, triangleGltf("../secret.bin", 36)));
        ImportResult r = GltfImporter::load(p.toStdString());
        // The buffer outside the folder is never read: the load fails (the mesh has no data).
        QVERIFY(!r.ok || r.scene.worldTriangleCount() == 0);
        QVERIFY((!r.ok && r.error.find("outside") != std::string::npos) || hasWarning(r, "outside"));
    }

    void absoluteAndFileUrisAreRefused()
    {
        std::string abs = m_outside.filePath("secret.bin").toStdString();
        for (const std::string& uri : {abs, "file://" + abs, std::string("%2E%2E/secret.bin")}) {
            QString p = m_outside.filePath("scene/abs.gltf");
            QVERIFY(writeText(p, triangleGltf(uri, 36)));
            ImportResult r = GltfImporter::load(p.toStdString());
            QVERIFY2(!r.ok || r.scene.worldTriangleCount() == 0, uri.c_str());
        }
    }

    void symlinkOutOfTheFolderIsRefused()
    {
        QString link = m_outside.filePath("scene/link.bin");
        QVERIFY(QFile::link(m_outside.filePath("secret.bin"), link));
        QString p = m_outside.filePath("scene/link.gltf");
        QVERIFY(writeText(p, triangleGltf("link.bin", 36)));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY(!r.ok || r.scene.worldTriangleCount() == 0);
    }

    void bufferInsideTheFolderLoads()
    {
        QFile::copy(m_outside.filePath("secret.bin"), m_outside.filePath("scene/ok.bin"));
        QString p = m_outside.filePath("scene/ok.gltf");
        QVERIFY(writeText(p, triangleGltf("ok.bin", 36)));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(1));
    }

    void missingTextureIsAWarning()
    {
        GltfBlob b = triangleBlob();
        QString p = m_outside.filePath("scene/notex.gltf");
        QVERIFY(writeText(p, triangleGltf(b.dataUri(), 36, "nothere.png")));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(1));
        QVERIFY(hasWarning(r, "nothere.png"));
        QVERIFY(!r.scene.images[0].pixels);
    }

    void accessorPastTheBufferIsSkipped()
    {
        GltfBlob b = triangleBlob();
        std::string json = triangleGltf(b.dataUri(), 36);
        // Claim 300 vertices in a 36-byte view.
        const std::string count = "\"count\":3";
        json.replace(json.find(count), count.size(), "\"count\":300");
        QString p = m_outside.filePath("scene/overrun.gltf");
        QVERIFY(writeText(p, json));
        ImportResult r = GltfImporter::load(p.toStdString());
        if (r.ok) {
            QCOMPARE(r.scene.worldTriangleCount(), std::size_t(0));
            QVERIFY(hasWarning(r, "past the end"));
        } else {
            QVERIFY(!r.error.empty());
        }
    }

    void indexPastTheVertexCountIsSkipped()
    {
        std::string json = badIndexGltf(triangleBlob());
        QString p = m_outside.filePath("scene/badindex.gltf");
        QVERIFY(writeText(p, json));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(0));
        QVERIFY(hasWarning(r, "index past the vertex count"));
    }

    void nodeCycleIsAnError()
    {
        GltfBlob b = triangleBlob();
        std::string json = triangleGltf(b.dataUri(), 36);
        const std::string nodes = "\"nodes\":[{\"mesh\":0}]";
        json.replace(json.find(nodes), nodes.size(), "\"nodes\":[{\"mesh\":0,\"children\":[1]},{\"children\":[0]}]");
        QString p = m_outside.filePath("scene/cycle.gltf");
        QVERIFY(writeText(p, json));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY(!r.ok);
        QVERIFY(r.error.find("twice") != std::string::npos);
    }

    void nanCoordinatesLoad()
    {
        GltfBlob b;
        b.append(std::vector<float>{0, 0, 0, NAN, 0, 0, 0, INFINITY, 0});
        std::string json = triangleGltf(b.dataUri(), 36);
        QString p = m_outside.filePath("scene/nan.gltf");
        QVERIFY(writeText(p, json));
        ImportResult r = GltfImporter::load(p.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        // Reported, and the triangle that touches them dropped (its primitive, left empty, too).
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(0));
        QVERIFY(r.scene.meshes[0].primitives.empty());
        bool reported = false;
        for (const std::string& w : r.warnings)
            reported |= w.find("NaN or infinite positions: 1 triangles dropped") != std::string::npos;
        QVERIFY(reported);

        // With a good triangle beside it, the good one stays, all finite.
        GltfBlob two;
        two.append(std::vector<float>{0, 0, 0, NAN, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0});
        std::string twoJson = triangleGltf(two.dataUri(), 72);
        const std::string count = "\"count\":3";
        QVERIFY(twoJson.find(count) != std::string::npos);
        twoJson.replace(twoJson.find(count), count.size(), "\"count\":6");
        const std::string length = "\"byteLength\":36";
        for (std::size_t at; (at = twoJson.find(length)) != std::string::npos;)
            twoJson.replace(at, length.size(), "\"byteLength\":72");
        QVERIFY(writeText(p, twoJson));
        r = GltfImporter::load(p.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(1));
        const Primitive& prim = r.scene.meshes[0].primitives.at(0);
        for (const glm::vec3& v : prim.positions)
            QVERIFY(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
        for (const glm::vec3& n : prim.normals)
            QVERIFY(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    }

    void noShellExpansion()
    {
        // "~" and "$HOME" are plain characters in a URI.
        for (const char* uri : {"~/secret.bin", "$HOME/secret.bin", "`id`.bin"}) {
            QString p = m_outside.filePath("scene/expand.gltf");
            QVERIFY(writeText(p, triangleGltf(uri, 36)));
            ImportResult r = GltfImporter::load(p.toStdString());
            QVERIFY(!r.ok || r.scene.worldTriangleCount() == 0);
        }
    }
};

QTEST_GUILESS_MAIN(HostileFilesTest)
#include "HostileFilesTest.moc"
