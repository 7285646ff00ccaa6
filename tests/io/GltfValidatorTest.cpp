// Every file the exporter writes passes the Khronos glTF-Validator with no errors: the built-in
// scene, the shared real scenes, assimp's glTF test models, hand-made layouts (sparse, strips,
// instancing, material extensions) and an OBJ, each saved as .gltf and as .glb.
// The validator is the npm package pinned in tools/validator (scripts/install-deps.sh installs it);
// without it the test skips, or fails where the environment variable CI is set.
#include "GltfWriterForTests.h"
#include "document/DefaultScene.h"
#include "io/GltfExporter.h"
#include "io/ImageDecoder.h"
#include "io/SceneImporter.h"

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace lucent;

namespace {
const QString kNode = QStringLiteral(LUCENT_NODE);
const QString kValidate = QStringLiteral(LUCENT_GLTF_VALIDATE);

QString scenePath(const char* rel) { return QStringLiteral(LUCENT_SCENES_DIR "/") + rel; }
QString assimpModel(const char* rel) { return QStringLiteral("/usr/share/assimp/models/") + rel; }

/// Why the validator cannot run here, or empty when it can.
QString validatorMissing()
{
    if (!QFileInfo(kNode).isExecutable())
        return "node not found (install nodejs)";
    const QString module = QFileInfo(kValidate).absolutePath() + "/node_modules/gltf-validator/package.json";
    if (!QFileInfo::exists(module))
        return "gltf-validator not installed: run scripts/install-deps.sh (npm ci --prefix tools/validator)";
    return {};
}

/// A 2x2 specular-glossiness texture (varying alpha) as a data URI.
std::string specularGlossinessPng()
{
    ImagePixels px;
    px.width = px.height = 2;
    px.rgba = {200, 100, 50, 0, 200, 100, 50, 90, 10, 20, 30, 180, 10, 20, 30, 255};
    const auto png = encodePng(px);
    const QByteArray bytes(reinterpret_cast<const char*>(png->data()), qsizetype(png->size()));
    return "data:image/png;base64," + bytes.toBase64().toStdString();
}

/// The scene a row names: "default", "generated:NAME" (a GltfWriterForTests file) or a path.
ImportResult loadSource(const QString& source, const QTemporaryDir& dir)
{
    if (source == "default") {
        ImportResult r;
        r.ok = true;
        r.scene = makeDefaultScene();
        return r;
    }
    QString path = source;
    if (source.startsWith("generated:")) {
        const QString name = source.mid(10);
        const std::string json = name == "sparse" ? sparseGltf()
                                 : name == "layouts" ? layoutsGltf()
                                 : name == "instanced" ? instancedGltf()
                                 : name == "specgloss" ? specularGlossinessGltf(specularGlossinessPng(), 0.7f, 0.3f)
                                                       : materialExtensionsGltf();
        path = dir.filePath("source/" + name + ".gltf");
        QDir().mkpath(dir.filePath("source"));
        writeText(path, json);
    }
    return SceneImporter::load(path.toStdString());
}
} // namespace

class GltfValidatorTest : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase()
    {
        const QString missing = validatorMissing();
        if (missing.isEmpty())
            return;
        if (qEnvironmentVariableIsSet("CI"))
            QFAIL(qPrintable("glTF-Validator required in CI: " + missing));
        QSKIP(qPrintable("glTF-Validator not available: " + missing));
    }

    void exportedFilesHaveNoErrors_data()
    {
        QTest::addColumn<QString>("source");
        QTest::newRow("default scene") << "default";
        QTest::newRow("cornell-box") << scenePath("cornell-box/CornellBox.glb");
        QTest::newRow("flight-helmet") << scenePath("flight-helmet/FlightHelmet.gltf");
        QTest::newRow("sponza (specular-glossiness)") << scenePath("sponza-dabrovic/sponza.gltf");
        QTest::newRow("cesium-man (skin)") << scenePath("cesium-man/CesiumMan.glb");
        QTest::newRow("fox (3 animations)") << scenePath("fox/Fox.glb");
        QTest::newRow("littlest-tokyo") << scenePath("littlest-tokyo/LittlestTokyo.glb");
        QTest::newRow("littlest-tokyo draco") << scenePath("littlest-tokyo/LittlestTokyo.draco.glb");
        QTest::newRow("iridescent-dish (transmission, volume)") << scenePath("iridescent-dish/IridescentDishWithOlives.glb");
        QTest::newRow("assimp simple_skin") << assimpModel("glTF2/simple_skin/simple_skin.gltf");
        QTest::newRow("assimp morph cube") << assimpModel("glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf");
        QTest::newRow("assimp cameras") << assimpModel("glTF2/cameras/Cameras.gltf");
        QTest::newRow("assimp texture transform") << assimpModel("glTF2/textureTransform/TextureTransformTest.gltf");
        QTest::newRow("assimp clearcoat") << assimpModel("glTF2/ClearCoat-glTF/ClearCoatTest.gltf");
        QTest::newRow("assimp embedded textures") << assimpModel("glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf");
        QTest::newRow("assimp two texcoords") << assimpModel("glTF2/BoxTexcoords-glTF/boxTexcoords.gltf");
        QTest::newRow("assimp 2CylinderEngine (degenerate triangles)") << assimpModel("glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
        QTest::newRow("assimp lines and points") << assimpModel("glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf");
        QTest::newRow("generated sparse") << "generated:sparse";
        QTest::newRow("generated layouts (strip, fan, strides)") << "generated:layouts";
        QTest::newRow("generated instancing") << "generated:instanced";
        QTest::newRow("generated material extensions") << "generated:materials";
        QTest::newRow("generated specular-glossiness textures") << "generated:specgloss";
        QTest::newRow("obj through assimp (textured)") << assimpModel("OBJ/spider.obj");
        QTest::newRow("fbx through assimp (bones as a skin)") << assimpModel("FBX/animation_with_skeleton.fbx");
        QTest::newRow("x through assimp (bones, 3 meshes)") << assimpModel("X/BCN_Epileptic.X");
        QTest::newRow("bvh through assimp (node animation)") << assimpModel("BVH/01_01.bvh");
        QTest::newRow("collada through assimp (node animation)") << assimpModel("Collada/anims_with_full_rotations_between_keys.DAE");
    }

    void exportedFilesHaveNoErrors()
    {
        QFETCH(QString, source);
        const bool isFile = source != "default" && !source.startsWith("generated:");
        if (isFile && !QFileInfo::exists(source))
            QSKIP(qPrintable("test scene not present: " + source));
        QTemporaryDir dir;
        ImportResult r = loadSource(source, dir);
        QVERIFY2(r.ok, r.error.c_str());

        QStringList outputs;
        for (const char* name : {"out/scene.gltf", "out/scene.glb"}) {
            const QString out = dir.filePath(name);
            QDir().mkpath(QFileInfo(out).absolutePath());
            std::string err = GltfExporter::save(r.scene, out.toStdString());
            QVERIFY2(err.empty(), err.c_str());
            outputs << out;
        }

        QProcess validator;
        validator.setProcessChannelMode(QProcess::MergedChannels);
        validator.start(kNode, QStringList{kValidate} + outputs);
        QVERIFY2(validator.waitForFinished(120000), "the validator did not finish within 120 s");
        const QString report = QString::fromUtf8(validator.readAll()).trimmed();
        QVERIFY2(validator.exitStatus() == QProcess::NormalExit && validator.exitCode() == 0,
                 qPrintable("glTF-Validator found errors:\n" + report));
        // Warnings do not fail the test but are shown, so they are seen and fixed where cheap.
        if (!report.contains(QRegularExpression("numWarnings=[1-9]")))
            return;
        qInfo().noquote() << report;
    }
};

QTEST_GUILESS_MAIN(GltfValidatorTest)
#include "GltfValidatorTest.moc"
