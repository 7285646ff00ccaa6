// Other formats through Assimp land in the same document as glTF, save as glTF and reopen
// equal; their side files (mtllib, textures) stay inside the folder.
#include "GltfWriterForTests.h"
#include "io/GltfExporter.h"
#include "document/AnimationEvaluator.h"
#include "io/SceneImporter.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace lucent;

namespace {
const QString kModels = QStringLiteral("/usr/share/assimp/models/");

void saveAndReopen(const Scene& s)
{
    QTemporaryDir dir;
    for (const char* name : {"out.gltf", "out.glb"}) {
        std::string err = GltfExporter::save(s, dir.filePath(name).toStdString());
        QVERIFY2(err.empty(), err.c_str());
        ImportResult again = SceneImporter::load(dir.filePath(name).toStdString());
        QVERIFY2(again.ok, again.error.c_str());
        QVERIFY2(again.scene.equivalent(s), (std::string(name) + ": " + firstDifference(s, again.scene)).c_str());
    }
}
} // namespace

class AssimpImportTest : public QObject
{
    Q_OBJECT
private slots:
    void formats_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<qint64>("triangles");
        QTest::newRow("obj box") << "OBJ/box.obj" << qint64(12);
        QTest::newRow("ply cube") << "PLY/cube.ply" << qint64(12);
        QTest::newRow("stl triangle") << "STL/triangle.stl" << qint64(1);
        QTest::newRow("fbx box") << "FBX/box.fbx" << qint64(12);
        QTest::newRow("collada") << "Collada/COLLADA.dae" << qint64(-1);
        QTest::newRow("3ds") << "3DS/fels.3ds" << qint64(-1);
    }

    void formats()
    {
        QFETCH(QString, file);
        QFETCH(qint64, triangles);
        if (!QFileInfo::exists(kModels + file))
            QSKIP(qPrintable("assimp-testmodels not installed: " + file));
        ImportResult r = SceneImporter::load((kModels + file).toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        if (triangles >= 0)
            QCOMPARE(qint64(r.scene.worldTriangleCount()), triangles);
        else
            QVERIFY(r.scene.worldTriangleCount() > 0);
        for (const Mesh& m : r.scene.meshes)
            for (const Primitive& p : m.primitives)
                if (p.mode == PrimitiveMode::Triangles)
                    QCOMPARE(p.normals.size(), p.positions.size());
        saveAndReopen(r.scene);
    }

    void nodeAnimationsImport_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("nodes");
        QTest::newRow("collada rotations between keys") << "Collada/anims_with_full_rotations_between_keys.DAE" << 129;
        QTest::newRow("bvh motion capture") << "BVH/01_01.bvh" << 38;
    }

    void nodeAnimationsImport()
    {
        QFETCH(QString, file);
        QFETCH(int, nodes);
        const QString f = kModels + file;
        if (!QFileInfo::exists(f))
            QSKIP("assimp-testmodels not installed");
        ImportResult r = SceneImporter::load(f.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(int(r.scene.nodes.size()), nodes);
        QCOMPARE(r.scene.animations.size(), std::size_t(1));
        const Animation& anim = r.scene.animations[0];
        QVERIFY(!anim.channels.empty());
        float end = 0.0f;
        for (const AnimationChannel& c : anim.channels) {
            QVERIFY(r.scene.node(c.node));
            const AnimationSampler& s = anim.samplers[std::size_t(c.sampler)];
            QCOMPARE(s.values.size(), s.times.size() * std::size_t(s.components));
            QVERIFY(std::is_sorted(s.times.begin(), s.times.end()));
            QVERIFY(std::adjacent_find(s.times.begin(), s.times.end()) == s.times.end()); // strictly
            if (c.path == AnimationPath::Rotation)
                for (std::size_t k = 0; k + 3 < s.values.size(); k += 4) {
                    const float len = std::sqrt(s.values[k] * s.values[k] + s.values[k + 1] * s.values[k + 1] +
                                                s.values[k + 2] * s.values[k + 2] + s.values[k + 3] * s.values[k + 3]);
                    QVERIFY(std::abs(len - 1.0f) < 1e-4f);
                }
            end = std::max(end, s.times.back());
        }
        QVERIFY(end > 0.0f);
        // Played, it moves something: some node's pose half way differs from the one at the start.
        const Pose start = AnimationEvaluator::evaluate(r.scene, anim, 0.0f);
        const Pose middle = AnimationEvaluator::evaluate(r.scene, anim, end * 0.5f);
        bool moved = false;
        for (const auto& [id, t] : middle.transforms)
            if (auto it = start.transforms.find(id); it != start.transforms.end())
                moved |= glm::length(t.translation - it->second.translation) > 1e-4f ||
                         std::abs(glm::dot(t.rotation, it->second.rotation)) < 0.9999f;
        QVERIFY(moved);
        saveAndReopen(r.scene); // and it survives as glTF
    }

    void objWithTexturesDecodesThem()
    {
        QString f = kModels + "OBJ/spider.obj";
        if (!QFileInfo::exists(f))
            QSKIP("assimp-testmodels not installed");
        ImportResult r = SceneImporter::load(f.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        int decoded = 0;
        for (const Image& img : r.scene.images)
            decoded += img.pixels && img.pixels->width > 0;
        QVERIFY2(decoded >= 1, "no texture of spider.obj was decoded");
        saveAndReopen(r.scene);
    }

    void mtllibOutsideTheFolderIsRefused()
    {
        QTemporaryDir outer;
        QDir(outer.path()).mkdir("scene");
        writeText(outer.filePath("secret.mtl"), "newmtl stolen\nKd 1 0 0\n");
        writeText(outer.filePath("scene/tri.obj"),
                  "mtllib ../secret.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl stolen\nf 1 2 3\n");
        ImportResult r = SceneImporter::load(outer.filePath("scene/tri.obj").toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(1));
        bool refused = false;
        for (const std::string& w : r.warnings)
            refused |= w.find("outside the scene's folder") != std::string::npos;
        QVERIFY(refused);
        for (const Material& m : r.scene.materials)
            QVERIFY2(m.baseColorFactor != glm::vec4(1, 0, 0, 1), "a material was read from outside the folder");
    }

    void garbageIsAClearError()
    {
        QTemporaryDir dir;
        writeText(dir.filePath("junk.ply"), "ply\nformat nonsense\n\x01\x02");
        ImportResult r = SceneImporter::load(dir.filePath("junk.ply").toStdString());
        QVERIFY(!r.ok);
        QVERIFY(r.error.find("junk.ply") != std::string::npos);
        QVERIFY(!SceneImporter::load(dir.filePath("none.obj").toStdString()).ok);
        QVERIFY(SceneImporter::fileFilter().find("*.obj") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(AssimpImportTest)
#include "AssimpImportTest.moc"
