// The outliner model under QAbstractItemModelTester, through deletes, undo, reparents, drops,
// duplicates and resets; the model's tree must equal the scene's after each.
#include "OutlinerModel.h"
#include "TestScenes.h"
#include "commands/DeleteNodeCommand.h"
#include "commands/DuplicateNodeCommand.h"
#include "commands/ReparentNodeCommand.h"
#include "document/DefaultScene.h"

#include <QAbstractItemModelTester>
#include <QMimeData>
#include <QSignalSpy>
#include <QTest>

#include <memory>

using namespace lucent;

class OutlinerModelTest : public QObject
{
    Q_OBJECT
private:
    std::unique_ptr<Document> m_doc;
    std::unique_ptr<OutlinerModel> m_model;
    std::unique_ptr<QAbstractItemModelTester> m_tester;

    NodeId node(const char* name) const { return test::findNode(m_doc->scene(), name); }

    void compareTree(const QModelIndex& parent, const std::vector<NodeId>& children)
    {
        QCOMPARE(m_model->rowCount(parent), int(children.size()));
        for (int i = 0; i < int(children.size()); ++i) {
            const QModelIndex index = m_model->index(i, 0, parent);
            QCOMPARE(m_model->nodeAt(index), children[i]);
            const Node* n = m_doc->scene().node(children[i]);
            QCOMPARE(index.data(Qt::EditRole).toString(), QString::fromStdString(n->name));
            QCOMPARE(m_model->parent(index), parent);
            QCOMPARE(m_model->indexOf(children[i]), index);
            compareTree(index, n->children);
            if (QTest::currentTestFailed())
                return;
        }
    }
    void verifyMatchesScene() { compareTree(QModelIndex(), m_doc->scene().roots); }

    QMimeData* dragOf(NodeId id) const { return m_model->mimeData({m_model->indexOf(id)}); }

private slots:
    void init()
    {
        m_doc = std::make_unique<Document>();
        m_doc->reset(makeDefaultScene(), QString());
        m_model = std::make_unique<OutlinerModel>(m_doc.get());
        m_tester = std::make_unique<QAbstractItemModelTester>(
            m_model.get(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    }
    void cleanup()
    {
        m_tester.reset();
        m_model.reset();
        m_doc.reset();
    }

    void mirrorsDefaultScene()
    {
        verifyMatchesScene();
        QCOMPARE(m_model->columnCount(), 2);
        QVERIFY(m_model->flags(m_model->indexOf(node("Floor"))) & Qt::ItemIsEditable);
        QVERIFY(!(m_model->flags(m_model->indexOf(node("Floor"), 1)) & Qt::ItemIsEditable));
        QCOMPARE(m_model->indexOf(node("Floor"), 1).data().toString(), QStringLiteral("Mesh"));
        QCOMPARE(m_model->indexOf(node("Sun"), 1).data().toString(), QStringLiteral("Light"));
    }

    void deleteAndUndo()
    {
        QPersistentModelIndex sun = m_model->indexOf(node("Sun"));
        QSignalSpy removed(m_model.get(), &QAbstractItemModel::rowsRemoved);
        QSignalSpy inserted(m_model.get(), &QAbstractItemModel::rowsInserted);
        QSignalSpy reset(m_model.get(), &QAbstractItemModel::modelReset);
        m_doc->undoStack()->push(new DeleteNodeCommand(m_doc.get(), node("Room")));
        verifyMatchesScene();
        QCOMPARE(removed.count(), 1); // the whole subtree in one signal
        QVERIFY(sun.isValid());
        QCOMPARE(m_model->nodeAt(sun), node("Sun")); // a persistent index follows its row
        m_doc->undoStack()->undo();
        verifyMatchesScene();
        QVERIFY(inserted.count() >= 1);
        m_doc->undoStack()->push(new DeleteNodeCommand(m_doc.get(), node("Blue box")));
        m_doc->undoStack()->push(new DeleteNodeCommand(m_doc.get(), node("Camera")));
        verifyMatchesScene();
        m_doc->undoStack()->undo();
        m_doc->undoStack()->undo();
        verifyMatchesScene();
        QCOMPARE(reset.count(), 0); // always precise signals, never a reset
    }

    void reparentKeepsPersistentIndexes()
    {
        const NodeId box = node("Blue box");
        QPersistentModelIndex boxIndex = m_model->indexOf(box);
        QSignalSpy moved(m_model.get(), &QAbstractItemModel::rowsMoved);
        // Under another parent, to the roots, in front of its old siblings, under a child of
        // its old sibling.
        m_doc->undoStack()->push(new ReparentNodeCommand(m_doc.get(), box, node("Room"), 1));
        verifyMatchesScene();
        QCOMPARE(m_model->nodeAt(boxIndex), box);
        m_doc->undoStack()->push(new ReparentNodeCommand(m_doc.get(), box, kNoNode, 0));
        verifyMatchesScene();
        m_doc->undoStack()->push(
            new ReparentNodeCommand(m_doc.get(), node("Props"), node("Floor"), -1));
        verifyMatchesScene();
        m_doc->undoStack()->push(
            new ReparentNodeCommand(m_doc.get(), node("Room"), node("Camera"), -1));
        verifyMatchesScene();
        QCOMPARE(moved.count(), 4);
        // The last root to the front: one move, the others keep their rows.
        m_doc->undoStack()->push(new ReparentNodeCommand(m_doc.get(), node("Camera"), kNoNode, 0));
        verifyMatchesScene();
        QCOMPARE(moved.count(), 5);
        for (int i = 0; i < 5; ++i) {
            m_doc->undoStack()->undo();
            verifyMatchesScene();
        }
        QCOMPARE(m_model->nodeAt(boxIndex), box);
        QCOMPARE(boxIndex.parent(), m_model->indexOf(node("Props")));
    }

    void duplicateAndReset()
    {
        m_doc->undoStack()->push(new DuplicateNodeCommand(m_doc.get(), node("Props")));
        verifyMatchesScene();
        QVERIFY(m_model->indexOf(test::findNode(m_doc->scene(), "Props (copy)")).isValid());
        m_doc->undoStack()->undo();
        verifyMatchesScene();
        Scene other;
        test::addNode(other, "only", kNoNode);
        m_doc->reset(other, QString());
        verifyMatchesScene();
        m_doc->reset(makeDefaultScene(), QString());
        verifyMatchesScene();
    }

    void renameThroughSetData()
    {
        QSignalSpy changed(m_model.get(), &QAbstractItemModel::dataChanged);
        const QModelIndex floor = m_model->indexOf(node("Floor"));
        QVERIFY(m_model->setData(floor, QStringLiteral("Ground")));
        QCOMPARE(m_doc->scene().node(m_model->nodeAt(floor))->name, std::string("Ground"));
        QCOMPARE(floor.data().toString(), QStringLiteral("Ground"));
        QCOMPARE(m_doc->undoStack()->count(), 1);
        QVERIFY(changed.count() >= 1);
        QVERIFY(m_model->setData(floor, QStringLiteral("Ground"))); // unchanged: no command
        QCOMPARE(m_doc->undoStack()->count(), 1);
        m_doc->undoStack()->undo();
        QCOMPARE(floor.data().toString(), QStringLiteral("Floor"));
    }

    void dropReparentsAndRefusesCycles()
    {
        const NodeId lamp = node("Lamp"), room = node("Room"), props = node("Props");
        std::unique_ptr<QMimeData> lampDrag(dragOf(lamp));
        QVERIFY(lampDrag->hasFormat(OutlinerModel::kMimeType));
        // Onto "Room": appended as its last child.
        QVERIFY(
            m_model->dropMimeData(lampDrag.get(), Qt::MoveAction, -1, -1, m_model->indexOf(room)));
        verifyMatchesScene();
        QCOMPARE(m_doc->scene().node(lamp)->parent, room);
        QCOMPARE(m_doc->scene().node(room)->children.back(), lamp);
        // Between roots: before row 0.
        QVERIFY(m_model->dropMimeData(lampDrag.get(), Qt::MoveAction, 0, 0, QModelIndex()));
        verifyMatchesScene();
        QCOMPARE(m_doc->scene().roots.front(), lamp);
        // Down within the same parent: the row counts the node in its old place.
        QVERIFY(m_model->dropMimeData(lampDrag.get(), Qt::MoveAction, 2, 0, QModelIndex()));
        verifyMatchesScene();
        QCOMPARE(m_doc->scene().roots[1], lamp);
        // A node under its own child: refused, nothing pushed.
        const int steps = m_doc->undoStack()->count();
        std::unique_ptr<QMimeData> propsDrag(dragOf(props));
        const QModelIndex sphere = m_model->indexOf(node("Gold sphere"));
        QVERIFY(!m_model->canDropMimeData(propsDrag.get(), Qt::MoveAction, -1, -1, sphere));
        QVERIFY(!m_model->dropMimeData(propsDrag.get(), Qt::MoveAction, -1, -1, sphere));
        QVERIFY(!m_model->canDropMimeData(propsDrag.get(), Qt::MoveAction, -1, -1,
                                          m_model->indexOf(props)));
        QCOMPARE(m_doc->undoStack()->count(), steps);
        verifyMatchesScene();
    }
};

QTEST_MAIN(OutlinerModelTest)
#include "OutlinerModelTest.moc"
