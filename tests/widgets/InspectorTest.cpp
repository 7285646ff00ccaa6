// The inspector without GL: spin box sessions are single undo steps, Euler angles round-trip,
// material factors and renames push commands and follow undo.
#include "ColorButton.h"
#include "InspectorDock.h"
#include "MaterialPanel.h"
#include "SessionSpinBox.h"
#include "TestScenes.h"
#include "TransformPanel.h"
#include "Vec3Edit.h"
#include "document/DefaultScene.h"

#include <QLineEdit>
#include <QTest>

#include <glm/gtc/quaternion.hpp>

using namespace lucent;

class InspectorTest : public QObject
{
    Q_OBJECT
private:
    Document m_doc;
    std::unique_ptr<InspectorDock> m_dock;

    NodeId node(const char* name) const { return test::findNode(m_doc.scene(), name); }
    SessionSpinBox* box(const char* name) const { return m_dock->findChild<SessionSpinBox*>(name); }
    const Transform& transformOf(NodeId id) const { return m_doc.scene().node(id)->transform; }

private slots:
    void init()
    {
        m_doc.reset(makeDefaultScene(), QString());
        m_dock = std::make_unique<InspectorDock>(&m_doc);
        m_dock->show();
    }
    void cleanup() { m_dock.reset(); }

    void showsSelection()
    {
        QCOMPARE(m_dock->node(), kNoNode);
        m_doc.setSelectedNode(node("Blue box"));
        QCOMPARE(m_dock->node(), node("Blue box"));
        QCOMPARE(m_dock->nameEdit()->text(), QStringLiteral("Blue box"));
        QCOMPARE(box("translationX")->value(), 1.3);
        QVERIFY(m_dock->materialPanel()->isVisibleTo(m_dock.get()));
        QCOMPARE(box("roughness")->value(), 0.35);
        m_doc.setSelectedNode(node("Sun")); // a light: no material
        QVERIFY(!m_dock->materialPanel()->isVisibleTo(m_dock.get()));
    }

    void spinBoxSessionIsOneUndoStep()
    {
        const NodeId id = node("Blue box");
        m_doc.setSelectedNode(id);
        const Transform before = transformOf(id);
        SessionSpinBox* y = box("translationY");
        y->setValue(1.0);
        y->setValue(1.5);
        y->setValue(2.0);
        emit y->editingFinished();
        QCOMPARE(transformOf(id).translation.y, 2.0f);
        QCOMPARE(transformOf(id).translation.x, before.translation.x); // untouched components exact
        QCOMPARE(m_doc.undoStack()->count(), 1);
        y->setValue(3.0); // a new session
        emit y->editingFinished();
        QCOMPARE(m_doc.undoStack()->count(), 2);
        m_doc.undoStack()->undo();
        m_doc.undoStack()->undo();
        QVERIFY(transformOf(id) == before);
        QVERIFY(std::abs(y->value() - before.translation.y) < 1e-4); // shown rounded
    }

    void eulerDegreesRoundTrip()
    {
        const NodeId id = node("Blue box");
        m_doc.setSelectedNode(id);
        // The default scene turns the box 25 degrees about Y.
        QVERIFY(std::abs(box("rotationY")->value() - 25.0) < 1e-3);
        box("rotationX")->setValue(120.0);
        emit box("rotationX")->editingFinished();
        const glm::quat expected = glm::quat(glm::radians(glm::vec3(120.0f, 25.0f, 0.0f)));
        QVERIFY(std::abs(std::abs(glm::dot(transformOf(id).rotation, expected)) - 1.0f) < 1e-5f);
        // What the user typed stays shown, even though eulerAngles() would say otherwise.
        QCOMPARE(box("rotationX")->value(), 120.0);
        QVERIFY(std::abs(box("rotationY")->value() - 25.0) < 1e-3);
    }

    void scaleAndRename()
    {
        const NodeId id = node("Gold sphere");
        m_doc.setSelectedNode(id);
        box("scaleZ")->setValue(3.0);
        emit box("scaleZ")->editingFinished();
        QCOMPARE(transformOf(id).scale, glm::vec3(1.0f, 1.0f, 3.0f));
        QLineEdit* name = m_dock->nameEdit();
        name->setText(QStringLiteral("Golden ball"));
        name->setModified(true);
        emit name->editingFinished();
        QCOMPARE(m_doc.scene().node(id)->name, std::string("Golden ball"));
        QCOMPARE(m_doc.undoStack()->count(), 2);
        m_doc.undoStack()->undo();
        QCOMPARE(name->text(), QStringLiteral("Gold sphere"));
    }

    void materialFactors()
    {
        const NodeId id = node("Gold sphere");
        m_doc.setSelectedNode(id);
        const int material =
            m_doc.scene().meshes[m_doc.scene().node(id)->mesh].primitives[0].material;
        QCOMPARE(m_dock->materialPanel()->material(), material);
        const Material before = m_doc.scene().materials[material];
        box("metallic")->setValue(0.5);
        box("metallic")->setValue(0.4);
        emit box("metallic")->editingFinished();
        box("roughness")->setValue(0.9);
        emit box("roughness")->editingFinished();
        box("alpha")->setValue(0.5);
        emit box("alpha")->editingFinished();
        box("emissiveStrength")->setValue(7.0);
        emit box("emissiveStrength")->editingFinished();
        const Material& m = m_doc.scene().materials[material];
        QCOMPARE(m.metallicFactor, 0.4f);
        QCOMPARE(m.roughnessFactor, 0.9f);
        QCOMPARE(m.baseColorFactor.a, 0.5f);
        QCOMPARE(glm::vec3(m.baseColorFactor), glm::vec3(before.baseColorFactor)); // rgb untouched
        QCOMPARE(m.emissiveStrength, 7.0f);
        QCOMPARE(m_doc.undoStack()->count(), 4);
        // The swatch shows the linear factor sRGB-encoded.
        const QColor swatch = m_dock->materialPanel()->baseColorButton()->color();
        QVERIFY(swatch.greenF() > before.baseColorFactor.g + 0.05f); // encoding brightens mid tones
        while (m_doc.undoStack()->canUndo())
            m_doc.undoStack()->undo();
        QVERIFY(m_doc.scene().materials[material] == before);
        QCOMPARE(box("metallic")->value(), double(before.metallicFactor));
    }

    void deletedSelectionEmptiesInspector()
    {
        m_doc.setSelectedNode(node("Blue box"));
        m_doc.setSelectedNode(kNoNode);
        QCOMPARE(m_dock->node(), kNoNode);
        QVERIFY(!m_dock->transformPanel()->isEnabled());
    }
};

QTEST_MAIN(InspectorTest)
#include "InspectorTest.moc"
