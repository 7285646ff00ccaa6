// RenderSceneBuilder: a partial refresh after an edit gives what a full build gives, and the
// RenderScene's figures match the document's.
#include "commands/SetMaterialFactorCommand.h"
#include "commands/SetTransformCommand.h"
#include "document/AnimationEvaluator.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfExporter.h"
#include "io/GltfImporter.h"

#include <QTemporaryDir>

#include <QElapsedTimer>
#include <QFileInfo>
#include <QTest>

#include <cmath>
#include <cstring>

using namespace lucent;

namespace {
template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameInstances(const RenderScene& a, const RenderScene& b)
{
    if (a.instances.size() != b.instances.size())
        return false;
    for (std::size_t i = 0; i < a.instances.size(); ++i)
        if (a.instances[i].world != b.instances[i].world || a.instances[i].mesh != b.instances[i].mesh ||
            a.instances[i].node != b.instances[i].node)
            return false;
    return true;
}
} // namespace

class RenderSceneBuilderTest : public QObject
{
    Q_OBJECT
private slots:
    void refreshAfterEditsEqualsFullBuild()
    {
        Document doc;
        doc.reset(makeDefaultScene(), {});
        RenderScene rs = RenderSceneBuilder::build(doc.scene());
        QCOMPARE(rs.triangleCount(), doc.scene().worldTriangleCount());
        unsigned pending = 0;
        connect(&doc, &Document::changed, this, [&](ChangeFlags f) { pending |= RenderSceneBuilder::renderChanges(f); });

        NodeId props = 0;
        for (const auto& [id, n] : doc.scene().nodes)
            if (n.name == "Props")
                props = id;
        Transform t = doc.scene().node(props)->transform;
        t.translation.x += 1.5f;
        doc.undoStack()->push(new SetTransformCommand(&doc, props, t));
        QVERIFY(pending & RenderChangeInstances);
        QVERIFY(!(pending & RenderChangeGeometry));
        RenderSceneBuilder::refresh(doc.scene(), rs, pending);
        pending = 0;
        RenderScene full = RenderSceneBuilder::build(doc.scene());
        QVERIFY(sameInstances(rs, full));
        QVERIFY(sameBytes(rs.lights, full.lights)); // the lamp moved with Props

        doc.undoStack()->push(new SetMaterialFactorCommand(&doc, 2, MaterialFactor::Roughness, glm::vec4(0.1f)));
        QCOMPARE(pending, unsigned(RenderChangeMaterials));
        RenderSceneBuilder::refresh(doc.scene(), rs, pending);
        full = RenderSceneBuilder::build(doc.scene());
        QVERIFY(sameBytes(rs.materials, full.materials));
        QVERIFY(sameBytes(rs.vertices, full.vertices));
        QVERIFY(sameBytes(rs.indices, full.indices));
    }

    /// KHR_materials_volume reaches the renderer as the Beer-Lambert coefficient
    /// -ln(attenuationColor) / attenuationDistance and the thickness; thin-walled (thickness 0)
    /// and infinite attenuationDistance carry no absorption.
    void materialVolumeBecomesAttenuation()
    {
        Scene scene = makeDefaultScene();
        QVERIFY(scene.materials.size() >= 4);
        for (int i = 0; i < 3; ++i)
            scene.materials[i].transmission = MaterialTransmission{1.0f, {}};
        scene.materials[0].volume = MaterialVolume{0.5f, {}, 2.0f, glm::vec3(0.8f, 0.5f, 0.0f)};
        scene.materials[1].volume = MaterialVolume{0.0f, {}, 2.0f, glm::vec3(0.5f)};
        scene.materials[2].volume = MaterialVolume{1.0f, {}, 0.0f, glm::vec3(0.5f)};
        const RenderScene rs = RenderSceneBuilder::build(scene);
        const glm::vec4 thick = rs.materials[0].volume;
        QCOMPARE(thick.w, 0.5f);
        QVERIFY(std::abs(thick.x - -std::log(0.8f) / 2.0f) < 1e-6f);
        QVERIFY(std::abs(thick.y - -std::log(0.5f) / 2.0f) < 1e-6f);
        // A black attenuation colour absorbs everything within a short distance, but stays finite.
        QVERIFY(std::isfinite(thick.z) && thick.z > 6.0f);
        QCOMPARE(rs.materials[1].volume, glm::vec4(0.0f));
        QCOMPARE(rs.materials[2].volume, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        QCOMPARE(rs.materials[3].volume, glm::vec4(0.0f));
    }

    void skinningFollowsTheJoints()
    {
        // One triangle bound half to a fixed root joint and fully to a joint that an animation
        // turns 90 degrees about Z.
        Scene s;
        Primitive p;
        p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        p.normals.assign(3, glm::vec3(0, 0, 1));
        p.indices = {0, 1, 2};
        p.joints0 = {glm::uvec4(0), glm::uvec4(1, 0, 0, 0), glm::uvec4(0, 1, 0, 0)};
        p.weights0 = {glm::vec4(1, 0, 0, 0), glm::vec4(1, 0, 0, 0), glm::vec4(0.5f, 0.5f, 0, 0)};
        s.meshes.push_back(Mesh{"m", {p}});
        auto add = [&](const char* name, NodeId parent) {
            Node n;
            n.id = s.nextNodeId++;
            n.name = name;
            n.parent = parent;
            s.nodes[n.id] = n;
            (parent ? s.nodes[parent].children : s.roots).push_back(n.id);
            return n.id;
        };
        NodeId root = add("root", kNoNode), bone = add("bone", root), skinned = add("skinned", kNoNode);
        s.nodes[skinned].mesh = 0;
        s.nodes[skinned].skin = 0;
        s.nodes[skinned].transform.translation = glm::vec3(100, 0, 0); // ignored for skinned meshes
        s.skins.push_back(Skin{"skin", {root, bone}, {glm::mat4(1.0f), glm::mat4(1.0f)}});
        Animation turn;
        glm::quat q = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
        turn.samplers.push_back(AnimationSampler{{0.0f}, {q.x, q.y, q.z, q.w}, 4, Interpolation::Linear});
        turn.channels.push_back(AnimationChannel{0, bone, AnimationPath::Rotation});
        s.animations.push_back(turn);

        RenderScene rest = RenderSceneBuilder::build(s);
        QCOMPARE(rest.instances.size(), std::size_t(1));
        QCOMPARE(rest.instances[0].world, glm::mat4(1.0f));
        const RenderMesh& restMesh = rest.meshes[rest.instances[0].mesh];
        const RenderPrimitive& rp = rest.primitives[restMesh.firstPrimitive];
        QCOMPARE(rest.vertices[rp.baseVertex + 1].position, glm::vec3(1, 0, 0)); // bind pose

        Pose pose = AnimationEvaluator::evaluate(s, s.animations[0], 0.0f);
        RenderScene posed = RenderSceneBuilder::build(s, &pose);
        const RenderPrimitive& pp = posed.primitives[posed.meshes[posed.instances[0].mesh].firstPrimitive];
        auto near = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };
        QVERIFY(near(posed.vertices[pp.baseVertex + 0].position, glm::vec3(0, 0, 0)));
        QVERIFY(near(posed.vertices[pp.baseVertex + 1].position, glm::vec3(0, 1, 0)));     // turned by the bone
        QVERIFY(near(posed.vertices[pp.baseVertex + 2].position, glm::vec3(-0.5f, 0.5f, 0))); // half of each
        QVERIFY(RenderSceneBuilder::deforms(s));

        // Influences 5-8 (JOINTS_1/WEIGHTS_1) count too: move vertex 0's weight over to them.
        Primitive& prim = s.meshes[0].primitives[0];
        prim.weights0[0] = glm::vec4(0.0f);
        prim.joints1 = {glm::uvec4(1, 0, 0, 0), glm::uvec4(0), glm::uvec4(0)};
        prim.weights1 = {glm::vec4(1, 0, 0, 0), glm::vec4(0), glm::vec4(0)};
        prim.positions[0] = glm::vec3(1, 0, 0);
        RenderScene eight = RenderSceneBuilder::build(s, &pose);
        const RenderPrimitive& ep = eight.primitives[eight.meshes[eight.instances[0].mesh].firstPrimitive];
        QVERIFY(near(eight.vertices[ep.baseVertex].position, glm::vec3(0, 1, 0)));

        // The skin, both influence sets and the animation survive a save.
        QTemporaryDir dir;
        QVERIFY(GltfExporter::save(s, dir.filePath("skin.glb").toStdString()).empty());
        ImportResult again = GltfImporter::load(dir.filePath("skin.glb").toStdString());
        QVERIFY2(again.ok, again.error.c_str());
        QVERIFY(again.scene.equivalent(s));
    }

    void morphTargetsBlendByWeight()
    {
        Scene s;
        Primitive p;
        p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        p.normals.assign(3, glm::vec3(0, 0, 1));
        p.indices = {0, 1, 2};
        p.targets.push_back(MorphTarget{{{0, 0, 2}, {0, 0, 0}, {0, 0, 0}}, {}});
        Mesh m{"m", {p}};
        m.weights = {0.25f};
        s.meshes.push_back(m);
        Node n;
        n.id = s.nextNodeId++;
        n.mesh = 0;
        s.nodes[n.id] = n;
        s.roots.push_back(n.id);
        RenderScene a = RenderSceneBuilder::build(s);
        const RenderPrimitive& pa = a.primitives[a.meshes[a.instances[0].mesh].firstPrimitive];
        QCOMPARE(a.vertices[pa.baseVertex].position, glm::vec3(0, 0, 0.5f)); // mesh default weight
        Pose pose;
        pose.weights[n.id] = {1.0f};
        RenderScene b = RenderSceneBuilder::build(s, &pose);
        const RenderPrimitive& pb = b.primitives[b.meshes[b.instances[0].mesh].firstPrimitive];
        QCOMPARE(b.vertices[pb.baseVertex].position, glm::vec3(0, 0, 2.0f));
    }

    void transformRefreshIsCheaperThanABuild()
    {
        // Not a timing assertion (machines are noisy): prints the figures for FlightHelmet.
        QString f = QStringLiteral(LUCENT_SCENES_DIR "/flight-helmet/FlightHelmet.gltf");
        if (!QFileInfo::exists(f))
            QSKIP("flight-helmet not present");
        ImportResult r = GltfImporter::load(f.toStdString());
        QVERIFY(r.ok);
        QElapsedTimer t;
        t.start();
        RenderScene rs = RenderSceneBuilder::build(r.scene);
        qint64 buildNs = t.nsecsElapsed();
        t.restart();
        RenderSceneBuilder::refresh(r.scene, rs, RenderChangeInstances | RenderChangeLights);
        qint64 refreshNs = t.nsecsElapsed();
        qInfo("FlightHelmet: full build %.2f ms, transform refresh %.3f ms", buildNs / 1e6, refreshNs / 1e6);
        QCOMPARE(rs.triangleCount(), std::size_t(94722));
    }
};

QTEST_GUILESS_MAIN(RenderSceneBuilderTest)
#include "RenderSceneBuilderTest.moc"
