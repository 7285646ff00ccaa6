// The Document's animation clock: the clip and time select the pose AnimationEvaluator gives,
// announce ChangePose, and stay out of the undo history and the modified state; a reset clears
// them; edits under an active clip show where no channel overrides them.
#include "TestScenes.h"
#include "commands/SetTransformCommand.h"
#include "document/AnimationEvaluator.h"
#include "document/Document.h"

#include <QSignalSpy>
#include <QTest>

using namespace lucent;

namespace {
/// One node, "Mover", with a clip that slides it from x = 0 to x = 2 over two seconds.
Scene slidingScene(NodeId* mover)
{
    Scene s;
    *mover = test::addNode(s, "Mover", kNoNode);
    Animation slide;
    slide.name = "Slide";
    AnimationSampler sampler;
    sampler.times = {0.0f, 2.0f};
    sampler.values = {0, 0, 0, 2, 0, 0};
    sampler.components = 3;
    slide.samplers.push_back(sampler);
    slide.channels.push_back(AnimationChannel{0, *mover, AnimationPath::Translation});
    s.animations.push_back(slide);
    return s;
}

bool samePose(const Pose& a, const Pose& b)
{
    return a.transforms == b.transforms && a.weights == b.weights;
}
} // namespace

class DocumentAnimationTest : public QObject
{
    Q_OBJECT
private slots:
    void clipAndTimeGiveTheEvaluatorsPose()
    {
        Document doc;
        NodeId mover;
        doc.reset(slidingScene(&mover), QString());
        QCOMPARE(doc.animation(), -1);
        QVERIFY(doc.pose().empty());
        QSignalSpy changes(&doc, &Document::changed);

        doc.setAnimation(0);
        QCOMPARE(doc.animation(), 0);
        QCOMPARE(changes.count(), 1);
        QCOMPARE(changes.last().at(0).toUInt(), unsigned(ChangePose));
        doc.setAnimationTime(0.5);
        QCOMPARE(doc.animationTime(), 0.5);
        QCOMPARE(changes.count(), 2);
        QCOMPARE(changes.last().at(0).toUInt(), unsigned(ChangePose));
        const Scene& s = doc.scene();
        QVERIFY(samePose(doc.pose(), AnimationEvaluator::evaluate(s, s.animations[0], 0.5f)));
        QCOMPARE(doc.pose().transforms.at(mover).translation.x, 0.5f);

        // The same values again announce nothing; an unknown clip is none.
        doc.setAnimation(0);
        doc.setAnimationTime(0.5);
        QCOMPARE(changes.count(), 2);
        doc.setAnimation(7);
        QCOMPARE(doc.animation(), -1);
        QVERIFY(doc.pose().empty());
        QCOMPARE(changes.count(), 3);
    }

    void playbackIsNotAnEdit()
    {
        Document doc;
        NodeId mover;
        doc.reset(slidingScene(&mover), QStringLiteral("/tmp/slide.gltf"));
        const Scene before = doc.scene();
        const quint64 version = doc.version();
        QSignalSpy modified(&doc, &Document::modifiedChanged);
        doc.setAnimation(0);
        for (double t : {0.25, 1.0, 1.75})
            doc.setAnimationTime(t);
        QVERIFY(!doc.isModified());
        QCOMPARE(modified.count(), 0);
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.undoStack()->isClean());
        QVERIFY(doc.scene() == before); // the pose is beside the scene, not in it
        // Render-relevant though: a progressive render restarts.
        QVERIFY(doc.version() > version);
    }

    void resetClearsTheClock()
    {
        Document doc;
        NodeId mover;
        doc.reset(slidingScene(&mover), QString());
        doc.setAnimation(0);
        doc.setAnimationTime(1.5);
        QSignalSpy changes(&doc, &Document::changed);
        doc.reset(slidingScene(&mover), QString());
        QCOMPARE(doc.animation(), -1);
        QCOMPARE(doc.animationTime(), 0.0);
        QVERIFY(doc.pose().empty());
        QCOMPARE(changes.count(), 1);
        QVERIFY(changes.last().at(0).toUInt() & ChangePose); // ChangeAll includes it
    }

    void editsShowUnderTheClipWhereNoChannelSetsThem()
    {
        Document doc;
        NodeId mover;
        doc.reset(slidingScene(&mover), QString());
        doc.setAnimation(0);
        doc.setAnimationTime(1.0);
        Transform edited = doc.scene().node(mover)->transform;
        edited.translation = glm::vec3(5, 6, 7); // the channel sets translation: overridden
        edited.scale = glm::vec3(3.0f);          // nothing animates scale: shows
        doc.undoStack()->push(new SetTransformCommand(&doc, mover, edited));
        const Transform& posed = doc.pose().transforms.at(mover);
        QCOMPARE(posed.translation, glm::vec3(1, 0, 0));
        QCOMPARE(posed.scale, glm::vec3(3.0f));
        // Undo is the scene's, the clock stays where it is.
        doc.undoStack()->undo();
        QCOMPARE(doc.pose().transforms.at(mover).scale, glm::vec3(1.0f));
        QCOMPARE(doc.animation(), 0);
        QCOMPARE(doc.animationTime(), 1.0);
    }
};

QTEST_MAIN(DocumentAnimationTest)
#include "DocumentAnimationTest.moc"
