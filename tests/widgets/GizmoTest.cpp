// Gizmo drags without GL: each press-to-release drag is exactly one undo step, translate and
// rotate follow world axes under a rotated parent, scale follows the node's own axes.
#include "Gizmo.h"
#include "TestScenes.h"

#include <QTest>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

using namespace lucent;

class GizmoTest : public QObject
{
    Q_OBJECT
private:
    Document m_doc;
    NodeId m_target = kNoNode;
    ScreenProjection m_view;

    glm::vec3 origin() const { return glm::vec3(m_doc.scene().worldMatrix(m_target)[3]); }
    float handleLength() const { return m_view.worldPerPixel(origin()) * Gizmo::kScreenSize; }
    QPointF pixel(const glm::vec3& p) const
    {
        QPointF px;
        bool visible = m_view.project(p, &px);
        Q_ASSERT(visible);
        return px;
    }
    /// Press at `from`, move to `to` in several steps, release.
    void drag(Gizmo& gizmo, const glm::vec3& from, const glm::vec3& to, int steps = 8)
    {
        QVERIFY(gizmo.beginDrag(m_view, pixel(from)));
        for (int i = 1; i <= steps; ++i)
            gizmo.drag(m_view, pixel(glm::mix(from, to, float(i) / steps)));
        gizmo.endDrag();
    }

private slots:
    void init()
    {
        Scene s;
        Transform parentT;
        parentT.translation = {0.5f, 0.0f, -1.0f};
        parentT.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
        const NodeId parent = test::addNode(s, "parent", kNoNode, parentT);
        Transform t;
        t.translation = {1.0f, 0.5f, 0.0f};
        t.scale = {1.0f, 2.0f, 1.0f};
        m_target = test::addNode(s, "target", parent, t);
        m_doc.reset(s, QString());
        m_doc.setSelectedNode(m_target);
        const glm::mat4 view =
            glm::lookAt(glm::vec3(1.5f, 4.0f, 9.0f), origin(), glm::vec3(0, 1, 0));
        m_view = ScreenProjection(view, glm::infinitePerspective(0.8f, 800.0f / 600.0f, 0.05f),
                                  QSizeF(800, 600));
    }

    void translateDragIsOneUndoStep()
    {
        Gizmo gizmo(&m_doc);
        gizmo.setMode(Gizmo::Mode::Translate);
        const glm::vec3 start = origin();
        const Transform before = m_doc.scene().node(m_target)->transform;
        const float L = handleLength();
        QCOMPARE(gizmo.hitTest(m_view, pixel(start + glm::vec3(L * 0.6f, 0, 0))), 0);
        QCOMPARE(gizmo.hitTest(m_view, pixel(start + glm::vec3(0, L * 0.6f, 0))), 1);
        QCOMPARE(gizmo.hitTest(m_view, pixel(start + glm::vec3(3 * L, 3 * L, 0))), Gizmo::kNoAxis);

        drag(gizmo, start + glm::vec3(L * 0.6f, 0, 0), start + glm::vec3(L * 0.6f + 1.5f, 0, 0));
        QCOMPARE(m_doc.undoStack()->count(), 1);
        const glm::vec3 moved = origin() - start;
        QVERIFY2(glm::length(moved - glm::vec3(1.5f, 0, 0)) < 1e-3f,
                 qPrintable(QString("%1 %2 %3").arg(moved.x).arg(moved.y).arg(moved.z)));

        m_doc.undoStack()->undo();
        QVERIFY(m_doc.scene().node(m_target)->transform == before);

        // A second drag is a second step, not merged into the first.
        m_doc.undoStack()->redo();
        drag(gizmo, origin() + glm::vec3(0, L * 0.6f, 0),
             origin() + glm::vec3(0, L * 0.6f - 0.5f, 0));
        QCOMPARE(m_doc.undoStack()->count(), 2);
        QVERIFY(glm::length(origin() - start - glm::vec3(1.5f, -0.5f, 0)) < 1e-3f);
    }

    void clickWithoutMovingPushesNothing()
    {
        Gizmo gizmo(&m_doc);
        const float L = handleLength();
        QVERIFY(gizmo.beginDrag(m_view, pixel(origin() + glm::vec3(0, 0, L * 0.6f))));
        QCOMPARE(gizmo.dragAxis(), 2);
        gizmo.drag(m_view, pixel(origin() + glm::vec3(0, 0, L * 0.6f)));
        gizmo.endDrag();
        QCOMPARE(m_doc.undoStack()->count(), 0);
    }

    void rotateAboutWorldAxis()
    {
        Gizmo gizmo(&m_doc);
        gizmo.setMode(Gizmo::Mode::Rotate);
        const glm::mat4 before = m_doc.scene().worldMatrix(m_target);
        const float L = handleLength();
        const glm::vec3 a = glm::normalize(glm::vec3(1, 0, 1)),
                        b = glm::normalize(glm::vec3(-1, 0, 1));
        QCOMPARE(gizmo.hitTest(m_view, pixel(origin() + a * L)), 1);
        // Along the ring, through the quarter turn in between.
        QVERIFY(gizmo.beginDrag(m_view, pixel(origin() + a * L)));
        for (int i = 1; i <= 10; ++i) {
            float t = float(i) / 10.0f;
            glm::vec3 dir = glm::normalize(glm::mix(a, b, t));
            gizmo.drag(m_view, pixel(origin() + dir * L));
        }
        gizmo.endDrag();
        QCOMPARE(m_doc.undoStack()->count(), 1);

        const glm::mat4 after = m_doc.scene().worldMatrix(m_target);
        const glm::mat3 expected = glm::mat3_cast(glm::rotation(a, b)) * glm::mat3(before);
        for (int c = 0; c < 3; ++c)
            QVERIFY2(glm::length(glm::mat3(after)[c] - expected[c]) < 1e-3f,
                     qPrintable(QString::number(c)));
        QVERIFY(glm::length(glm::vec3(after[3]) - glm::vec3(before[3])) <
                1e-4f); // rotates in place
    }

    void scaleAlongLocalAxis()
    {
        Gizmo gizmo(&m_doc);
        gizmo.setMode(Gizmo::Mode::Scale);
        const Transform before = m_doc.scene().node(m_target)->transform;
        const glm::vec3 axis = glm::normalize(glm::vec3(m_doc.scene().worldMatrix(m_target)[0]));
        QVERIFY(std::abs(axis.z) > 0.99f); // the parent's quarter turn makes local X world -Z
        const float L = handleLength();
        drag(gizmo, origin() + axis * (L * 0.6f), origin() + axis * (L * 1.6f));
        QCOMPARE(m_doc.undoStack()->count(), 1);
        const Transform t = m_doc.scene().node(m_target)->transform;
        QVERIFY2(std::abs(t.scale.x - 2.0f * before.scale.x) < 1e-3f,
                 qPrintable(QString::number(t.scale.x)));
        QCOMPARE(t.scale.y, before.scale.y);
        QCOMPARE(t.scale.z, before.scale.z);
        QVERIFY(t.translation == before.translation);
    }

    void linesOnlyWithSelection()
    {
        Gizmo gizmo(&m_doc);
        QVERIFY(!gizmo.lines(m_view).empty());
        QCOMPARE(gizmo.lines(m_view).size() % 2, std::size_t(0)); // GL_LINES pairs
        m_doc.setSelectedNode(kNoNode);
        QVERIFY(gizmo.lines(m_view).empty());
        QVERIFY(!gizmo.beginDrag(m_view, QPointF(400, 300)));
    }
};

QTEST_GUILESS_MAIN(GizmoTest)
#include "GizmoTest.moc"
