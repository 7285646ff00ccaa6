// The BVH dock on the built-in scene: one table row per mesh BLAS with the triangle counts a
// SceneBvh built directly has, plus the TLAS; node boxes drawn as 24 vertices per box of the
// depth range (every mesh, the selected node's mesh only, the TLAS), cleared when hidden or off,
// capped on a dense mesh; the heat image of the viewport's view, different from another camera;
// an edit rebuilds the trees with the newest scene.
#include "BvhDock.h"
#include "Viewport.h"
#include "TestScenes.h"
#include "commands/SetTransformCommand.h"
#include "document/DefaultScene.h"
#include "document/Document.h"
#include "document/MeshShapes.h"
#include "document/RenderSceneBuilder.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <set>

using namespace lucent;

namespace {
/// Nodes of `bvh` at depths [lo, hi], by a walk of the test's own.
std::size_t nodesInRange(const Bvh& bvh, int lo, int hi)
{
    std::size_t count = 0;
    std::vector<std::pair<std::uint32_t, int>> stack{{0u, 0}};
    while (!stack.empty()) {
        auto [i, depth] = stack.back();
        stack.pop_back();
        count += depth >= lo && depth <= hi;
        const shared::GpuBvhNode& n = bvh.nodes[i];
        if (n.triangleCount == 0) {
            stack.push_back({n.firstChildOrTriangle, depth + 1});
            stack.push_back({n.firstChildOrTriangle + 1, depth + 1});
        }
    }
    return count;
}
} // namespace

class BvhDockTest : public QObject
{
    Q_OBJECT
    Document m_doc;
    std::unique_ptr<Viewport> m_viewport;
    std::unique_ptr<BvhDock> m_dock;

    /// Boxes the dock should draw for all meshes, or for the instances of `node` only.
    std::size_t expectedBoxes(int lo, int hi, NodeId node = kNoNode) const
    {
        const BvhInspection& in = *m_dock->inspection();
        std::size_t boxes = 0;
        for (const RenderInstance& inst : in.scene().instances)
            if ((node == kNoNode || inst.node == node) && in.bvh().blases()[inst.mesh].built)
                boxes += nodesInRange(in.bvh().blases()[inst.mesh].bvh, lo, hi);
        return boxes;
    }

    bool waitForBuild()
    {
        QSignalSpy built(m_dock.get(), &BvhDock::built);
        return built.wait(120000);
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_doc.reset(makeDefaultScene(), QString());
        m_viewport = std::make_unique<Viewport>(&m_doc); // never shown: it builds its scene on the CPU
        m_viewport->resize(320, 240);
        m_dock = std::make_unique<BvhDock>(m_viewport.get(), &m_doc);
        m_dock->resize(900, 400);
        QSignalSpy built(m_dock.get(), &BvhDock::built);
        m_dock->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_dock.get()));
        QVERIFY(m_dock->isBuilding() || built.count() > 0);
        QVERIFY(built.count() > 0 || built.wait(120000));
        QVERIFY(m_dock->inspection());
    }

    void tableHasOneRowPerMeshBlasAndTheTlas()
    {
        const RenderScene rs = RenderSceneBuilder::build(m_doc.scene());
        SceneBvh direct;
        direct.build(rs);
        QTableWidget* table = m_dock->table();
        QCOMPARE(std::size_t(table->rowCount()), direct.builtBlasCount() + 1);
        QCOMPARE(direct.builtBlasCount(), m_doc.scene().meshes.size()); // each default mesh is used once
        int tlasRows = 0;
        std::set<int> meshesSeen;
        for (int row = 0; row < table->rowCount(); ++row) {
            const int mesh = table->item(row, BvhDock::ColumnName)->data(Qt::UserRole).toInt();
            const QString name = table->item(row, BvhDock::ColumnName)->text();
            if (mesh < 0) {
                ++tlasRows;
                QCOMPARE(table->item(row, BvhDock::ColumnInstances)->data(Qt::DisplayRole).toLongLong(),
                         qlonglong(direct.tlasInstances().size()));
                continue;
            }
            meshesSeen.insert(mesh);
            QCOMPARE(name, QString::fromStdString(m_doc.scene().meshes[std::size_t(mesh)].name));
            QCOMPARE(table->item(row, BvhDock::ColumnTriangles)->data(Qt::DisplayRole).toLongLong(),
                     qlonglong(direct.blases()[std::size_t(mesh)].triangles.size()));
            QVERIFY(table->item(row, BvhDock::ColumnNodes)->data(Qt::DisplayRole).toLongLong() >= 1);
            QVERIFY(table->item(row, BvhDock::ColumnSah)->data(Qt::DisplayRole).toDouble() > 0.0);
        }
        QCOMPARE(tlasRows, 1);
        QCOMPARE(meshesSeen.size(), m_doc.scene().meshes.size());
        // The sphere has 48 x 24 quads' worth of triangles, more than a box's 12.
        const NodeId sphere = test::findNode(m_doc.scene(), "Gold sphere");
        QVERIFY(direct.blases()[std::size_t(m_doc.scene().node(sphere)->mesh)].triangles.size() > 12);
        QVERIFY(m_dock->statusText().contains(QString::number(direct.builtBlasCount())));
    }

    void boxesOfTheDepthRange()
    {
        m_dock->setBoxScope(BvhBoxScope::AllMeshes);
        m_dock->setDepthRange(0, 0);
        const std::size_t roots = expectedBoxes(0, 0);
        QCOMPARE(roots, m_dock->inspection()->scene().instances.size()); // one root box per instance
        QCOMPARE(m_dock->overlayLines().size(), 24 * roots);
        QCOMPARE(m_dock->boxesDrawn(), roots);
        m_dock->setDepthRange(0, 3);
        const std::size_t shallow = expectedBoxes(0, 3);
        QVERIFY(shallow > roots);
        QCOMPARE(m_dock->overlayLines().size(), 24 * shallow);
        m_dock->setDepthRange(2, 5);
        QCOMPARE(m_dock->overlayLines().size(), 24 * expectedBoxes(2, 5));
        QVERIFY(m_dock->boxStatusText().contains(QString::number(expectedBoxes(2, 5))));
        // A root box of a translated instance lies in world space, not at the origin.
        m_dock->setDepthRange(0, 0);
        const NodeId pillar = test::findNode(m_doc.scene(), "Marble pillar");
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        for (const RenderInstance& inst : m_dock->inspection()->scene().instances)
            if (inst.node == pillar)
                m_dock->inspection()->scene().extendByInstance(inst, lo, hi);
        bool found = false;
        for (const OverlayVertex& v : m_dock->overlayLines())
            found |= glm::all(glm::lessThan(glm::abs(v.position - lo), glm::vec3(1e-4f)));
        QVERIFY(found);
    }

    void selectedNodesMeshOnly()
    {
        m_dock->setDepthRange(0, 4);
        m_dock->setBoxScope(BvhBoxScope::SelectedNode);
        m_doc.setSelectedNode(kNoNode);
        QCOMPARE(m_dock->overlayLines().size(), std::size_t(0));
        const NodeId sphere = test::findNode(m_doc.scene(), "Gold sphere");
        m_doc.setSelectedNode(sphere);
        const std::size_t boxes = expectedBoxes(0, 4, sphere);
        QVERIFY(boxes > 1);
        QVERIFY(boxes < expectedBoxes(0, 4));
        QCOMPARE(m_dock->overlayLines().size(), 24 * boxes);
        // Every vertex within the sphere's world box: no other mesh's boxes.
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        for (const RenderInstance& inst : m_dock->inspection()->scene().instances)
            if (inst.node == sphere)
                m_dock->inspection()->scene().extendByInstance(inst, lo, hi);
        for (const OverlayVertex& v : m_dock->overlayLines())
            QVERIFY(glm::all(glm::greaterThanEqual(v.position, lo - 1e-4f)) &&
                    glm::all(glm::lessThanEqual(v.position, hi + 1e-4f)));
        // Selecting a node without a mesh draws nothing and says why.
        m_doc.setSelectedNode(test::findNode(m_doc.scene(), "Props"));
        QCOMPARE(m_dock->overlayLines().size(), std::size_t(0));
        QVERIFY(m_dock->boxStatusText().contains("Props"));
        m_doc.setSelectedNode(kNoNode);
    }

    void topLevelBoxes()
    {
        m_dock->setBoxScope(BvhBoxScope::TopLevel);
        m_dock->setDepthRange(0, 64);
        const std::size_t nodes = nodesInRange(m_dock->inspection()->bvh().tlas(), 0, 64);
        QCOMPARE(m_dock->overlayLines().size(), 24 * nodes);
        // Leaves hold instances: at least as many boxes as half the instances, plus the root.
        QVERIFY(nodes >= 1 + m_dock->inspection()->scene().instances.size() / 2);
    }

    void hiddenOrOffDrawsNothing()
    {
        m_dock->setBoxScope(BvhBoxScope::AllMeshes);
        m_dock->setDepthRange(0, 2);
        const std::size_t shown = m_dock->overlayLines().size();
        QVERIFY(shown > 0);
        m_dock->setBoxesShown(false);
        QVERIFY(m_dock->overlayLines().empty());
        m_dock->setBoxesShown(true);
        QCOMPARE(m_dock->overlayLines().size(), shown);
        m_dock->hide();
        QVERIFY(m_dock->overlayLines().empty());
        m_dock->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_dock.get()));
        QCOMPARE(m_dock->overlayLines().size(), shown);
    }

    void heatImageFollowsTheCamera()
    {
        QSignalSpy updated(m_dock.get(), &BvhDock::heatUpdated);
        m_dock->updateHeat();
        QVERIFY(updated.wait(120000));
        QTRY_VERIFY_WITH_TIMEOUT(!m_dock->isHeatBusy(), 120000); // an earlier request's answer may come first
        const std::vector<float> before = m_dock->heat();
        const QImage image = m_dock->heatImage();
        QCOMPARE(image.width(), BvhDock::kHeatWidth);
        QCOMPARE(image.height(), BvhDock::kHeatWidth * 240 / 320);
        QCOMPARE(before.size(), std::size_t(image.width()) * image.height() * 2);
        float most = 0.0f;
        for (std::size_t i = 0; i < before.size(); i += 2)
            most = std::max(most, before[i]);
        QVERIFY(most >= 2.0f); // rays that hit the room enter the TLAS and a BLAS
        QVERIFY(m_dock->heatStatusText().contains("max"));

        // Turned to look elsewhere: the dock notices by itself and traces again.
        CameraController& camera = m_viewport->cameraController();
        RenderCamera turned = camera.camera();
        turned.view = glm::rotate(glm::mat4(1.0f), glm::radians(40.0f), glm::vec3(0, 1, 0)) * turned.view;
        camera.setCamera(turned, 5.0f);
        QTRY_VERIFY_WITH_TIMEOUT(m_dock->heat() != before && !m_dock->isHeatBusy(), 120000);
        QVERIFY(m_dock->heatImage() != image);
    }

    void editRebuildsWithTheNewestScene()
    {
        const NodeId box = test::findNode(m_doc.scene(), "Blue box");
        Transform t = m_doc.scene().node(box)->transform;
        // Two edits in a row: the build shown is the one of the second.
        t.translation.x += 0.5f;
        m_doc.undoStack()->push(new SetTransformCommand(&m_doc, box, t));
        t.translation.x += 0.5f;
        m_doc.undoStack()->push(new SetTransformCommand(&m_doc, box, t));
        const glm::mat4 wanted = m_doc.scene().worldMatrix(box);
        QVERIFY(waitForBuild());
        QVERIFY(!m_dock->isBuilding());
        bool found = false;
        for (const RenderInstance& inst : m_dock->inspection()->scene().instances)
            if (inst.node == box) {
                found = true;
                QVERIFY(glm::all(glm::lessThan(glm::abs(inst.world[3] - wanted[3]), glm::vec4(1e-5f))));
            }
        QVERIFY(found);
    }

    void manyBoxesAreCapped()
    {
        Scene dense = makeDefaultScene();
        Mesh mesh;
        mesh.name = "Dense sphere";
        mesh.primitives.push_back(shapes::sphere(1.0f, 256, 128));
        dense.meshes.push_back(mesh);
        test::addNode(dense, "Dense", kNoNode, {}, int(dense.meshes.size()) - 1);
        QSignalSpy built(m_dock.get(), &BvhDock::built);
        m_doc.reset(std::move(dense), QString());
        QVERIFY(m_dock->overlayLines().empty()); // the old scene's boxes go at once
        QVERIFY(built.wait(120000));
        QCOMPARE(m_dock->table()->rowCount(), int(m_doc.scene().meshes.size()) + 1);
        m_dock->setBoxScope(BvhBoxScope::AllMeshes);
        m_dock->setDepthRange(0, 64);
        QCOMPARE(m_dock->boxesInRange(), expectedBoxes(0, 64));
        QVERIFY(m_dock->boxesInRange() > BvhDock::kBoxCap);
        QCOMPARE(m_dock->boxesDrawn(), BvhDock::kBoxCap);
        QCOMPARE(m_dock->overlayLines().size(), 24 * BvhDock::kBoxCap);
        QVERIFY(m_dock->boxStatusText().contains(QLocale().toString(qlonglong(BvhDock::kBoxCap))));
    }

    void cleanupTestCase()
    {
        m_dock.reset();
        m_viewport.reset();
    }
};

QTEST_MAIN(BvhDockTest)
#include "BvhDockTest.moc"
