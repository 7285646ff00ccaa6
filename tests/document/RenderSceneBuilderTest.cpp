// RenderSceneBuilder: a partial refresh after an edit gives what a full build gives, and the
// RenderScene's figures match the document's.
#include "commands/SetMaterialFactorCommand.h"
#include "commands/SetTransformCommand.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QTest>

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
