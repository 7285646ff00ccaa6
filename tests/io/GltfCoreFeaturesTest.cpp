// glTF core features beyond the first slice: sparse accessors, TEXCOORD_1, COLOR_0,
// KHR_texture_transform, and the required/optional extension policy; each survives a save.
#include "GltfWriterForTests.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfExporter.h"
#include "io/GltfImporter.h"
#include "io/SceneImages.h"

#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>

#include <QBuffer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace lucent;

namespace {
std::string pngDataUri()
{
    QImage img(2, 1, QImage::Format_RGBA8888);
    img.setPixelColor(0, 0, Qt::black);
    img.setPixelColor(1, 0, Qt::white);
    QByteArray bytes;
    QBuffer buf(&bytes);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "PNG");
    return "data:image/png;base64," + bytes.toBase64().toStdString();
}

/// A 16x16 WebP, left half red, right half green (wide enough for lossy WebP's 2x2 chroma),
/// written by OpenImageIO, as a data URI.
std::string webpDataUri(const QTemporaryDir& dir)
{
    const std::string file = dir.filePath("t.webp").toStdString();
    auto out = OIIO::ImageOutput::create(file);
    std::vector<std::uint8_t> px(16 * 16 * 3, 0);
    for (int i = 0; i < 16 * 16; ++i)
        px[std::size_t(i * 3 + (i % 16 < 8 ? 0 : 1))] = 255;
    if (!out || !out->open(file, OIIO::ImageSpec(16, 16, 3, OIIO::TypeDesc::UINT8)) ||
        !out->write_image(OIIO::TypeDesc::UINT8, px.data()))
        return {};
    out->close();
    QFile f(QString::fromStdString(file));
    f.open(QIODevice::ReadOnly);
    return "data:image/webp;base64," + f.readAll().toBase64().toStdString();
}

ImportResult loadText(const QTemporaryDir& dir, const std::string& json)
{
    QString p = dir.filePath("t.gltf");
    writeText(p, json);
    return GltfImporter::load(p.toStdString());
}

} // namespace

class GltfCoreFeaturesTest : public QObject
{
    Q_OBJECT
private slots:
    void sparseAccessorsReplaceElements()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, sparseGltf());
        QVERIFY2(r.ok, r.error.c_str());
        const auto& over = r.scene.meshes[0].primitives[0].positions;
        QCOMPARE(over[0], glm::vec3(0, 0, 0));
        QCOMPARE(over[1], glm::vec3(1, 0, 0));
        QCOMPARE(over[2], glm::vec3(5, 5, 5)); // replaced
        const auto& zeros = r.scene.meshes[0].primitives[1].positions;
        QCOMPARE(zeros[0], glm::vec3(0));
        QCOMPARE(zeros[1], glm::vec3(1, 2, 3));
        QCOMPARE(zeros[2], glm::vec3(0));
        // Saved densely, read back the same.
        std::string err = GltfExporter::save(r.scene, dir.filePath("out.glb").toStdString());
        QVERIFY2(err.empty(), err.c_str());
        ImportResult again = GltfImporter::load(dir.filePath("out.glb").toStdString());
        QVERIFY(again.ok && again.scene.equivalent(r.scene));
    }

    void sparseIndexPastTheEndIsSkipped()
    {
        QTemporaryDir dir;
        std::string json = sparseGltf();
        // Point the first sparse accessor's index view at the u8 index "1"... then claim 4 entries.
        const std::string from = "\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":1";
        json.replace(json.find(from), from.size(), "\"sparse\":{\"count\":4,\"indices\":{\"bufferView\":1");
        ImportResult r = loadText(dir, json);
        if (r.ok) {
            QVERIFY(hasWarning(r, "sparse accessor"));
            QCOMPARE(r.scene.meshes[0].primitives.size(), std::size_t(1)); // the broken one is skipped
        } else {
            QVERIFY(!r.error.empty());
        }
    }

    void unsupportedRequiredExtensionIsAnError()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, extensionsGltf("\"EXT_made_up\"", "\"EXT_made_up\""));
        QVERIFY(!r.ok);
        QVERIFY2(r.error.find("EXT_made_up") != std::string::npos, r.error.c_str());
    }

    void unsupportedOptionalExtensionIsAWarning()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, extensionsGltf("\"EXT_made_up\",\"KHR_texture_transform\"", ""));
        QVERIFY2(r.ok, r.error.c_str());
        QVERIFY(hasWarning(r, "EXT_made_up"));
        QVERIFY(!hasWarning(r, "KHR_texture_transform"));
        // A supported required extension opens.
        r = loadText(dir, extensionsGltf("\"KHR_mesh_quantization\"", "\"KHR_mesh_quantization\""));
        QVERIFY2(r.ok, r.error.c_str());
    }

    void materialExtensionsSurviveASave()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, materialExtensionsGltf());
        QVERIFY2(r.ok, r.error.c_str());
        QVERIFY(r.warnings.empty());
        const Material& coat = r.scene.materials[0];
        QVERIFY(coat.clearcoat && coat.ior && coat.specular && !coat.unlit);
        QCOMPARE(coat.clearcoat->factor, 0.8f);
        QCOMPARE(*coat.ior, 1.33f);
        QCOMPARE(coat.specular->colorFactor, glm::vec3(1.0f, 0.5f, 0.25f));
        QVERIFY(r.scene.materials[1].unlit);
        QVERIFY(!r.scene.materials[1].transmission && !r.scene.materials[1].ior);
        std::string err = GltfExporter::save(r.scene, dir.filePath("m.glb").toStdString());
        QVERIFY2(err.empty(), err.c_str());
        ImportResult again = GltfImporter::load(dir.filePath("m.glb").toStdString());
        QVERIFY(again.ok);
        QVERIFY(again.scene.materials == r.scene.materials);
        // Extras survive, as canonical JSON.
        QCOMPARE(r.scene.materials[0].extras, std::string("{\"author\":\"someone\"}"));
        const Node& n = again.scene.nodes.begin()->second;
        QCOMPARE(n.extras, std::string("{\"lod\":[1,2.5],\"ok\":true,\"tag\":\"hero\"}"));
        QVERIFY(again.scene.equivalent(r.scene));
    }

    void iridescentDishTransmissionAndVolume()
    {
        QString f = QStringLiteral(LUCENT_SCENES_DIR "/iridescent-dish/IridescentDishWithOlives.glb");
        if (!QFileInfo::exists(f))
            QSKIP("iridescent-dish not present");
        ImportResult r = GltfImporter::load(f.toStdString());
        QVERIFY(r.ok);
        bool glass = false;
        for (const Material& m : r.scene.materials)
            glass |= m.transmission && m.transmission->factor > 0.0f && m.volume && m.volume->thicknessFactor > 0.0f && m.ior;
        QVERIFY2(glass, "no transmissive volume material read");
        for (const std::string& w : r.warnings)
            QVERIFY2(w.find("not supported") == std::string::npos, w.c_str());
    }

    void gpuInstancingDrawsEveryInstance()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, instancedGltf());
        QVERIFY2(r.ok, r.error.c_str());
        QVERIFY(r.warnings.empty());
        QCOMPARE(r.scene.worldTriangleCount(), std::size_t(3));
        RenderScene rs = RenderSceneBuilder::build(r.scene);
        QCOMPARE(rs.instances.size(), std::size_t(3));
        for (int i = 0; i < 3; ++i)
            QCOMPARE(glm::vec3(rs.instances[i].world[3]), glm::vec3(2.0f * i, 1.0f, 0.0f)); // node * instance
        for (const char* name : {"i.gltf", "i.glb"}) {
            QVERIFY(GltfExporter::save(r.scene, dir.filePath(name).toStdString()).empty());
            ImportResult again = GltfImporter::load(dir.filePath(name).toStdString());
            QVERIFY2(again.ok && again.scene.equivalent(r.scene), name);
        }
    }

    void multipleScenesShowTheDefaultAndKeepTheOthers()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, multiSceneGltf());
        QVERIFY2(r.ok, r.error.c_str());
        const Scene& s = r.scene;
        // The default scene ("Main") is the document: its roots, its triangles only.
        QCOMPARE(s.sceneName, std::string("Main"));
        QCOMPARE(s.sceneIndex, 1);
        QCOMPARE(s.roots.size(), std::size_t(2));
        QCOMPARE(s.node(s.roots[0])->name, std::string("parent"));
        QCOMPARE(s.node(s.roots[1])->name, std::string("shared"));
        QCOMPARE(s.worldTriangleCount(), std::size_t(2)); // child + shared, not "only in Extra"
        QCOMPARE(s.depthFirst().size(), std::size_t(3));
        // The others are kept, with the root they share.
        QCOMPARE(s.otherScenes.size(), std::size_t(2));
        QCOMPARE(s.otherScenes[0].name, std::string("First"));
        QCOMPARE(s.otherScenes[0].roots, std::vector<NodeId>{s.roots[1]});
        QCOMPARE(s.otherScenes[1].name, std::string("Extra"));
        QCOMPARE(s.node(s.otherScenes[1].roots.at(0))->name, std::string("only in Extra"));
        QCOMPARE(s.nodes.size(), std::size_t(4));
        // What the renderer draws is the shown scene.
        QCOMPARE(RenderSceneBuilder::build(s).instances.size(), std::size_t(2));

        for (const char* name : {"multi.gltf", "multi.glb"}) {
            std::string err = GltfExporter::save(s, dir.filePath(name).toStdString());
            QVERIFY2(err.empty(), err.c_str());
            ImportResult again = GltfImporter::load(dir.filePath(name).toStdString());
            QVERIFY2(again.ok, again.error.c_str());
            QVERIFY2(again.scene.equivalent(s), name);
        }
        // Deleting the other scene's only node: that scene is written empty, not broken.
        Scene edited = s;
        edited.removeSubtree(edited.otherScenes[1].roots[0]);
        const std::string err = GltfExporter::save(edited, dir.filePath("edited.gltf").toStdString());
        QVERIFY2(err.empty(), err.c_str());
        ImportResult again = GltfImporter::load(dir.filePath("edited.gltf").toStdString());
        QVERIFY2(again.ok, again.error.c_str());
        QCOMPARE(again.scene.otherScenes.size(), std::size_t(2));
        QVERIFY(again.scene.otherScenes[1].roots.empty());
        QCOMPARE(again.scene.worldTriangleCount(), std::size_t(2));
    }

    void editorStateTravelsInTheFile()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, instancedGltf());
        QVERIFY2(r.ok, r.error.c_str());
        Scene s = r.scene;
        // Nothing to say: no extension written.
        QVERIFY(GltfExporter::save(s, dir.filePath("plain.gltf").toStdString()).empty());
        QFile plain(dir.filePath("plain.gltf"));
        QVERIFY(plain.open(QIODevice::ReadOnly));
        QVERIFY(!plain.readAll().contains("LUCENT_editor"));

        RenderCamera view;
        view.view = glm::lookAt(glm::vec3(3, 2, 5), glm::vec3(0), glm::vec3(0, 1, 0));
        view.yfov = 0.6f;
        view.znear = 0.01f;
        s.editor.view = view;
        s.editor.render.exposure = 2.5f;
        s.editor.render.shadows = false;
        s.editor.render.shadowMapSize = 4096;
        // VXGI and its grid (the voxel-grid bounds the user set) travel with the file too.
        s.editor.render.vxgi = true;
        s.editor.render.rayTracedShadows = true;
        s.editor.render.coneTemporalFrames = 4;
        s.editor.render.bloom = true;
        s.editor.render.bloomThreshold = 2.5f;
        s.editor.render.bloomStrength = 0.25f;
        // The inspector's render settings: SSAO, the tonemapper, cone scale, culling.
        s.editor.render.ssao = true;
        s.editor.render.ssaoRadius = 1.25f;
        s.editor.render.ssaoIntensity = 2.5f;
        s.editor.render.tonemapper = Tonemapper::Agx;
        s.editor.render.coneTraceScale = 3;
        s.editor.render.frustumCulling = false;
        s.editor.render.highlightSelection = false;
        s.editor.render.taa = true;
        s.editor.render.renderScale = 0.75f;
        s.editor.render.ssr = true;
        s.editor.render.ssrMaxDistance = 4.5f;
        s.editor.render.ssrMaxRoughness = 0.25f;
        s.editor.render.atmosphere = true;
        s.editor.render.volumetric = true;
        s.editor.render.fogDensity = 0.125f;
        s.editor.render.fogAnisotropy = -0.25f;
        s.editor.render.oit = true;
        s.editor.render.voxels.resolution = 256;
        s.editor.render.voxels.automaticBounds = false;
        s.editor.render.voxels.min = glm::vec3(-2.5f, 0.0f, -1.25f);
        s.editor.render.voxels.max = glm::vec3(2.5f, 3.0f, 1.75f);
        s.editor.render.voxels.anisotropic = false;
        s.editor.render.voxels.bounces = 2;
        for (const char* name : {"state.gltf", "state.glb"}) {
            QVERIFY(GltfExporter::save(s, dir.filePath(name).toStdString()).empty());
            ImportResult again = GltfImporter::load(dir.filePath(name).toStdString());
            QVERIFY2(again.ok, again.error.c_str());
            QVERIFY(again.warnings.empty());
            QVERIFY(again.scene.editor.view.has_value());
            QCOMPARE(again.scene.editor.view->view, view.view); // floats written as doubles: exact
            QCOMPARE(again.scene.editor.render.exposure, 2.5f);
            QVERIFY(again.scene.editor == s.editor);
            QVERIFY(again.scene.equivalent(s));
        }
        // Used, never required: other viewers ignore it.
        QFile f(dir.filePath("state.gltf"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject json = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(json["extensionsUsed"].toArray().contains("LUCENT_editor"));
        QVERIFY(!json["extensionsRequired"].toArray().contains("LUCENT_editor"));

        // A hand-edited state: bad values keep their defaults, with warnings; the file opens.
        QJsonObject ext = json["extensions"].toObject()["LUCENT_editor"].toObject();
        QJsonObject render = ext["render"].toObject();
        render["exposure"] = "bright";
        render["shadowMapSize"] = 1000; // not a power of two
        QCOMPARE(render["tonemapper"].toString(), QStringLiteral("agx"));
        render["tonemapper"] = "filmic"; // no such curve
        render["ssaoRadius"] = -1.0;     // below the smallest radius
        render["ssaoIntensity"] = 7.0;   // beyond 5
        render["coneTraceScale"] = 0;    // below 1
        QCOMPARE(render["renderScale"].toDouble(), 0.75);
        render["renderScale"] = 0.25;    // below RenderSettings::kMinRenderScale
        render["ssrMaxRoughness"] = 2.0; // beyond 1
        render["fogAnisotropy"] = 1.0;   // beyond 0.95
        QJsonObject grid = render["voxelGrid"].toObject();
        grid["resolution"] = 100000;                // beyond 512
        grid["min"] = QJsonArray{0.0, 5.0, 0.0};    // above max in y: not a box
        render["voxelGrid"] = grid;
        ext["render"] = render;
        QJsonObject viewJson = ext["view"].toObject();
        QJsonArray matrix = viewJson["matrix"].toArray();
        matrix.removeLast();
        viewJson["matrix"] = matrix;
        ext["view"] = viewJson;
        ext["animation"] = 99; // no such clip
        QJsonObject exts = json["extensions"].toObject();
        exts["LUCENT_editor"] = ext;
        json["extensions"] = exts;
        QFile edited(dir.filePath("edited.gltf"));
        QVERIFY(edited.open(QIODevice::WriteOnly));
        edited.write(QJsonDocument(json).toJson());
        edited.close();
        QFile::copy(dir.filePath("state.bin"), dir.filePath("edited.bin")); // keep the buffer uri valid
        ImportResult bad = GltfImporter::load(dir.filePath("edited.gltf").toStdString());
        QVERIFY2(bad.ok, bad.error.c_str());
        QVERIFY(!bad.scene.editor.view.has_value());
        QCOMPARE(bad.scene.editor.render.exposure, 1.0f);
        QCOMPARE(bad.scene.editor.render.shadowMapSize, 2048);
        QCOMPARE(bad.scene.editor.render.shadows, false); // the valid value is kept
        QCOMPARE(bad.scene.editor.render.tonemapper, Tonemapper::Aces);
        QCOMPARE(bad.scene.editor.render.ssaoRadius, RenderSettings{}.ssaoRadius);
        QCOMPARE(bad.scene.editor.render.ssaoIntensity, RenderSettings{}.ssaoIntensity);
        QCOMPARE(bad.scene.editor.render.coneTraceScale, RenderSettings{}.coneTraceScale);
        QCOMPARE(bad.scene.editor.render.renderScale, RenderSettings{}.renderScale);
        QVERIFY(bad.scene.editor.render.taa);
        QCOMPARE(bad.scene.editor.render.ssrMaxRoughness, RenderSettings{}.ssrMaxRoughness);
        QCOMPARE(bad.scene.editor.render.ssrMaxDistance, 4.5f);
        QVERIFY(bad.scene.editor.render.ssr && bad.scene.editor.render.atmosphere);
        QCOMPARE(bad.scene.editor.render.fogAnisotropy, RenderSettings{}.fogAnisotropy);
        QCOMPARE(bad.scene.editor.render.fogDensity, 0.125f);
        QVERIFY(bad.scene.editor.render.ssao); // valid values next to them are kept
        QVERIFY(!bad.scene.editor.render.frustumCulling);
        auto warned = [&bad](const char* what) {
            return std::any_of(bad.warnings.begin(), bad.warnings.end(),
                               [what](const std::string& w) { return w.find(what) != std::string::npos; });
        };
        for (const char* key : {"tonemapper", "ssaoRadius", "ssaoIntensity", "coneTraceScale", "renderScale", "shadowMapSize",
                                "ssrMaxRoughness", "fogAnisotropy"})
            QVERIFY2(warned(key), key);
        QCOMPARE(bad.scene.editor.render.voxels.resolution, 128);
        QVERIFY(bad.scene.editor.render.voxels.automaticBounds); // bad bounds: the scene's box
        QCOMPARE(bad.scene.editor.render.voxels.bounces, 2);
        QVERIFY(bad.scene.editor.render.vxgi);
        QCOMPARE(bad.scene.editor.animation, -1);
        QVERIFY(bad.warnings.size() >= 2);
    }

    void webpTextures_data()
    {
        QTest::addColumn<bool>("withFallback");
        QTest::newRow("webp with png fallback") << true;
        QTest::newRow("webp only (required)") << false;
    }

    void webpTextures()
    {
        QFETCH(bool, withFallback);
        QTemporaryDir dir;
        const std::string webp = webpDataUri(dir);
        QVERIFY(!webp.empty());
        ImportResult r = loadText(dir, webpTextureGltf(webp, withFallback ? pngDataUri() : std::string()));
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.textures.size(), std::size_t(1));
        const Texture& t = r.scene.textures[0];
        QCOMPARE(t.image, 0); // the WebP image is the one drawn
        QCOMPARE(t.fallbackImage, withFallback ? 1 : -1);
        QCOMPARE(r.scene.images[0].mimeType, std::string("image/webp"));
        const auto& px = r.scene.images[0].pixels;
        QVERIFY(px && px->width == 16 && px->height == 16);
        QVERIFY(px->rgba[0] > 230 && px->rgba[1] < 25);        // red on the left
        QVERIFY(px->rgba[15 * 4] < 25 && px->rgba[15 * 4 + 1] > 230); // green on the right
        for (const char* name : {"out.gltf", "out.glb"}) {
            std::string err = GltfExporter::save(r.scene, dir.filePath(name).toStdString());
            QVERIFY2(err.empty(), err.c_str());
            ImportResult again = GltfImporter::load(dir.filePath(name).toStdString());
            QVERIFY2(again.ok, again.error.c_str());
            QVERIFY2(again.scene.equivalent(r.scene), firstDifference(again.scene, r.scene).c_str());
            auto& used = again.scene.extensionsUsed;
            QVERIFY(std::find(used.begin(), used.end(), "EXT_texture_webp") != used.end());
        }
        // Required exactly when there is no fallback: readers without WebP must refuse it.
        QFile gltf(dir.filePath("out.gltf"));
        QVERIFY(gltf.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(gltf.readAll()).object();
        QCOMPARE(json["extensionsRequired"].toArray().contains("EXT_texture_webp"), !withFallback);
        QCOMPARE(json["textures"].toArray()[0].toObject().contains("source"), withFallback);
    }

    void specularGlossinessTexturesConvertPerPixel_data()
    {
        QTest::addColumn<bool>("deferred");
        QTest::newRow("decoded on import") << false;
        QTest::newRow("decoded later, saved before") << true;
    }

    // KHR_materials_pbrSpecularGlossiness with textures: glossiness (alpha) becomes a derived
    // roughness image, G = 1 - glossinessFactor * A; the texture's RGB stays the specular colour.
    void specularGlossinessTexturesConvertPerPixel()
    {
        QFETCH(bool, deferred);
        QTemporaryDir dir;
        QImage sg(4, 1, QImage::Format_RGBA8888);
        const int alpha[4] = {0, 64, 128, 255};
        for (int x = 0; x < 4; ++x)
            sg.setPixelColor(x, 0, QColor(200, 100, 50, alpha[x]));
        QByteArray bytes;
        QBuffer buf(&bytes);
        buf.open(QIODevice::WriteOnly);
        sg.save(&buf, "PNG");
        const std::string uri = "data:image/png;base64," + bytes.toBase64().toStdString();
        QString path = dir.filePath("sg.gltf");
        writeText(path, specularGlossinessGltf(uri, 0.5f, 0.25f));
        ImportResult r = GltfImporter::load(path.toStdString(), deferred ? ImageDecoding::Deferred : ImageDecoding::Now);
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.textures.size(), std::size_t(2));
        QCOMPARE(r.scene.images.size(), std::size_t(2));
        const Material& m = r.scene.materials[0];
        QCOMPARE(m.baseColorFactor, glm::vec4(0.5f, 0.6f, 0.7f, 1.0f));
        QCOMPARE(m.baseColorTexture.texture, 0);
        QCOMPARE(m.metallicFactor, 0.0f); // not the file's metallic-roughness fallback (0.7)
        QCOMPARE(m.roughnessFactor, 1.0f);
        QCOMPARE(m.metallicRoughnessTexture.texture, 1);
        QCOMPARE(r.scene.textures[1].sampler, 0); // sampled like its source
        QVERIFY(m.specular && m.ior);
        QCOMPARE(m.specular->colorFactor, glm::vec3(0.25f));
        QCOMPARE(m.specular->colorTexture.texture, 0);
        QCOMPARE(*m.ior, 1000.0f);
        const Image& derived = r.scene.images[1];
        QVERIFY(derived.derived && derived.derived->source == 0);
        QCOMPARE(bool(derived.pixels), !deferred);
        if (deferred) {
            // Saved before the editor decoded anything: the exporter derives it itself.
            QCOMPARE(SceneImages::pendingDerived(r.scene), std::vector<int>{1});
        } else {
            QVERIFY(derived.pixels->width == 4 && derived.pixels->height == 1);
            for (int x = 0; x < 4; ++x) {
                const int expected = int(std::lround((1.0 - 0.5 * alpha[x] / 255.0) * 255.0));
                QCOMPARE(int(derived.pixels->rgba[std::size_t(x) * 4 + 1]), expected);
                QCOMPARE(int(derived.pixels->rgba[std::size_t(x) * 4 + 2]), 0); // metallic 0
            }
        }
        // Saved as metallic-roughness with KHR_materials_specular and _ior; the roughness image
        // is a PNG that reads back with the same pixels.
        std::string err = GltfExporter::save(r.scene, dir.filePath("out.gltf").toStdString());
        QVERIFY2(err.empty(), err.c_str());
        ImportResult again = GltfImporter::load(dir.filePath("out.gltf").toStdString());
        QVERIFY2(again.ok, again.error.c_str());
        const auto& used = again.scene.extensionsUsed;
        QVERIFY(std::find(used.begin(), used.end(), "KHR_materials_pbrSpecularGlossiness") == used.end());
        const Material& back = again.scene.materials[0];
        QCOMPARE(back.metallicRoughnessTexture.texture, 1);
        QCOMPARE(*back.ior, 1000.0f);
        const auto& px = again.scene.images[1].pixels;
        QVERIFY(px && px->width == 4);
        for (int x = 0; x < 4; ++x)
            QCOMPARE(int(px->rgba[std::size_t(x) * 4 + 1]), int(std::lround((1.0 - 0.5 * alpha[x] / 255.0) * 255.0)));
    }

    void specularGlossinessWithoutTexture()
    {
        QTemporaryDir dir;
        QString path = dir.filePath("sg.gltf");
        std::string json = specularGlossinessGltf(pngDataUri(), 0.8f, 0.04f);
        const std::string tex = R"(,"specularGlossinessTexture":{"index":0,"texCoord":0})";
        QVERIFY(json.find(tex) != std::string::npos);
        json.erase(json.find(tex), tex.size());
        writeText(path, json);
        ImportResult r = GltfImporter::load(path.toStdString());
        QVERIFY2(r.ok, r.error.c_str());
        QCOMPARE(r.scene.textures.size(), std::size_t(1)); // nothing derived
        const Material& m = r.scene.materials[0];
        QVERIFY(!m.metallicRoughnessTexture.valid());
        QVERIFY(std::abs(m.roughnessFactor - 0.2f) < 1e-6f);
        QCOMPARE(m.specular->colorFactor, glm::vec3(0.04f));
        QVERIFY(!m.specular->colorTexture.valid());
    }

    void texCoord1ColorAndTextureTransform()
    {
        QTemporaryDir dir;
        ImportResult r = loadText(dir, texturedAttributesGltf(pngDataUri()));
        QVERIFY2(r.ok, r.error.c_str());
        const Primitive& p = r.scene.meshes[0].primitives[0];
        QCOMPARE(p.texcoords1.size(), std::size_t(3));
        QCOMPARE(p.texcoords1[1], glm::vec2(1, 0));
        QCOMPARE(p.colors0.size(), std::size_t(3));
        QCOMPARE(p.colors0[0], glm::vec4(1, 0, 0, 1)); // RGB u8 normalized, alpha 1
        QCOMPARE(p.colors0[2], glm::vec4(0, 0, 1, 1));
        const Material& m = r.scene.materials[0];
        QVERIFY(m.baseColorTexture.transform.has_value());
        const TextureTransform& t = *m.baseColorTexture.transform;
        QCOMPARE(t.offset, glm::vec2(0.5f, 0.25f));
        QCOMPARE(t.scale, glm::vec2(2.0f, 3.0f));
        QCOMPARE(t.rotation, 0.3f);
        QCOMPARE(m.baseColorTexture.uvSet(), 1); // the transform's texCoord overrides
        QCOMPARE(m.emissiveTexture.uvSet(), 1);
        QVERIFY(!m.emissiveTexture.transform);
        // The matrix follows the extension's reference: T * R * S.
        glm::vec3 uv = t.matrix() * glm::vec3(1.0f, 0.0f, 1.0f);
        QVERIFY(std::abs(uv.x - (0.5f + 2.0f * std::cos(0.3f))) < 1e-5f);
        QVERIFY(std::abs(uv.y - (0.25f + 2.0f * std::sin(0.3f))) < 1e-5f);
        for (const char* name : {"out.gltf", "out.glb"}) {
            std::string err = GltfExporter::save(r.scene, dir.filePath(name).toStdString());
            QVERIFY2(err.empty(), err.c_str());
            ImportResult again = GltfImporter::load(dir.filePath(name).toStdString());
            QVERIFY2(again.ok, again.error.c_str());
            QVERIFY2(again.scene.equivalent(r.scene), name);
            QVERIFY(std::find(again.scene.extensionsUsed.begin(), again.scene.extensionsUsed.end(),
                              "KHR_texture_transform") != again.scene.extensionsUsed.end());
        }
    }
};

QTEST_GUILESS_MAIN(GltfCoreFeaturesTest)
#include "GltfCoreFeaturesTest.moc"
