// Animation playback in the editor window (Xvfb + llvmpipe) on CesiumMan, a skinned glTF: the
// Animation menu lists the clips, choosing one and a time re-skins the viewport's render scene,
// Play advances and loops the clock in real time, Rewind returns to 0, the status bar shows the
// clock, and none of it is an edit (no undo step, not modified, nothing for the autosave).
#include "AnimationControls.h"
#include "CameraPathRecorder.h"
#include "Autosave.h"
#include "MainWindow.h"
#include "SurfaceFormat.h"
#include "Viewport.h"
#include "commands/RenameNodeCommand.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <memory>

using namespace lucent;

namespace {
std::vector<glm::vec3> positions(const RenderScene& rs)
{
    std::vector<glm::vec3> out;
    for (const RenderVertex& v : rs.vertices)
        out.push_back(v.position);
    return out;
}
} // namespace

class AnimationPlaybackTest : public QObject
{
    Q_OBJECT
private:
    std::unique_ptr<MainWindow> m_window;

    Document* doc() const { return m_window->document(); }
    QAction* action(const char* name) const { return m_window->findChild<QAction*>(name); }
    /// The clip entries of the Animation menu (data: the clip index, -1 for "No animation").
    QList<QAction*> clipEntries() const
    {
        QList<QAction*> entries;
        for (QAction* a : m_window->animationMenu()->actions())
            if (a->isCheckable() && a->objectName() != QLatin1String("actionRecordCameraPath"))
                entries.append(a);
        return entries;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_widgets_animation_playback"));
    }
    void init()
    {
        const QString path = QStringLiteral(LUCENT_SCENES_DIR "/cesium-man/CesiumMan.glb");
        if (!QFile::exists(path))
            QSKIP("shared scene cesium-man not present");
        QSettings().clear();
        m_window = std::make_unique<MainWindow>();
        m_window->setInteractive(false);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QVERIFY2(m_window->openFile(path), qPrintable(m_window->lastError()));
    }
    void cleanup() { m_window.reset(); }

    void menuListsTheClips()
    {
        const QList<QAction*> entries = clipEntries();
        QCOMPARE(entries.size(), int(doc()->scene().animations.size()) + 1);
        QCOMPARE(entries.first()->data().toInt(), -1);
        QVERIFY(entries.first()->isChecked());
        for (int i = 0; i < int(doc()->scene().animations.size()); ++i) {
            QCOMPARE(entries.at(i + 1)->data().toInt(), i);
            QCOMPARE(entries.at(i + 1)->text(), m_window->animationControls()->clipName(i));
        }
        QVERIFY(!action("actionPlayPause")->isEnabled());
        QVERIFY(!action("actionRewind")->isEnabled());
        QCOMPARE(action("actionPlayPause")->shortcut(), QKeySequence(Qt::Key_P));
        QCOMPARE(action("actionRewind")->shortcut(), QKeySequence(Qt::SHIFT | Qt::Key_P));
        // A New document has no clips: the menu follows.
        m_window->newDocument();
        QCOMPARE(clipEntries().size(), int(doc()->scene().animations.size()) + 1);
    }

    void clipAndTimeReskinTheRenderScene()
    {
        Viewport* vp = m_window->viewport();
        const std::vector<glm::vec3> rest = positions(vp->renderScene());
        QVERIFY(!rest.empty());
        action("actionAnimation0")->trigger();
        QCOMPARE(doc()->animation(), 0);
        QVERIFY(action("actionAnimation0")->isChecked());
        QVERIFY(action("actionPlayPause")->isEnabled());
        doc()->setAnimationTime(1.0);
        const std::vector<glm::vec3> posed = positions(vp->renderScene());
        QCOMPARE(posed.size(), rest.size());
        QVERIFY(posed != rest);
        doc()->setAnimationTime(1.5);
        QVERIFY(positions(vp->renderScene()) != posed);
        // The status bar shows the clip and its clock.
        auto* label = m_window->findChild<QLabel*>("animationLabel");
        QVERIFY(label && !label->isHidden());
        QVERIFY2(label->text().startsWith(m_window->animationControls()->clipName(0)) &&
                     label->text().contains(QStringLiteral("t = ")),
                 qPrintable(label->text()));
        // Back to no clip: the scene's own transforms, no clock shown.
        action("actionNoAnimation")->trigger();
        QCOMPARE(positions(vp->renderScene()), rest);
        QVERIFY(label->isHidden());
        QVERIFY(!action("actionPlayPause")->isEnabled());
        QVERIFY(!doc()->isModified());
        QCOMPARE(doc()->undoStack()->count(), 0);
    }

    void playAdvancesLoopsAndRewinds()
    {
        action("actionAnimation0")->trigger();
        AnimationControls* controls = m_window->animationControls();
        const double duration = doc()->scene().animations[0].duration();
        QVERIFY(duration > 0.5);
        action("actionPlayPause")->trigger();
        QVERIFY(controls->isPlaying());
        QTRY_VERIFY(doc()->animationTime() > 0.1);
        // Near the end it wraps round to the start.
        doc()->setAnimationTime(duration - 0.05);
        QTRY_VERIFY(doc()->animationTime() < duration / 2);
        action("actionPlayPause")->trigger();
        QVERIFY(!controls->isPlaying());
        const double paused = doc()->animationTime();
        QTest::qWait(150);
        QCOMPARE(doc()->animationTime(), paused);
        action("actionRewind")->trigger();
        QCOMPARE(doc()->animationTime(), 0.0);
        QVERIFY(!doc()->isModified());
        QCOMPARE(doc()->undoStack()->count(), 0);
        // A new scene stops playback.
        action("actionPlayPause")->trigger();
        m_window->newDocument();
        QVERIFY(!controls->isPlaying());
        QCOMPARE(doc()->animation(), -1);
    }

    void playbackAloneIsNothingToAutosave()
    {
        Autosave* autosave = m_window->autosave();
        autosave->setInterval(20);
        QSignalSpy saved(autosave, &Autosave::saved);
        // Unmodified: playing starts no autosave at all.
        action("actionAnimation0")->trigger();
        action("actionPlayPause")->trigger();
        QTest::qWait(200);
        QVERIFY(!autosave->isActive());
        QCOMPARE(saved.count(), 0);
        // Modified and autosaved: playing on writes nothing new, the next edit does.
        doc()->undoStack()->push(new RenameNodeCommand(doc(), doc()->scene().roots.front(), "Man"));
        QTRY_COMPARE(saved.count(), 1);
        const double before = doc()->animationTime();
        QTest::qWait(300);
        QVERIFY(doc()->animationTime() != before); // still playing
        QCOMPARE(saved.count(), 1);
        doc()->undoStack()->push(
            new RenameNodeCommand(doc(), doc()->scene().roots.front(), "Cesium"));
        QTRY_COMPARE(saved.count(), 2);
    }

    void recordingTheCameraAddsAClipThatUndoes()
    {
        // Ctrl+R, the view turned while samples are taken, Ctrl+R again: a new clip, selected,
        // playable, one undo step; undo takes it away again.
        const int clips = int(doc()->scene().animations.size());
        QAction* record = action("actionRecordCameraPath");
        QVERIFY(record && record->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_R));
        CameraPathRecorder* recorder = m_window->cameraRecorder();
        record->trigger();
        QVERIFY(recorder->recording());
        CameraController& camera = m_window->viewport()->cameraController();
        for (int i = 0; i < 6; ++i) {
            QTest::qWait(40);
            camera.look(20.0f, 0.0f);
            recorder->sample();
        }
        record->trigger();
        QVERIFY(!recorder->recording());
        QCOMPARE(int(doc()->scene().animations.size()), clips + 1);
        QCOMPARE(doc()->animation(), clips);
        QVERIFY(action("actionPlayPause")->isEnabled());
        QCOMPARE(clipEntries().size(), clips + 2);
        QVERIFY(doc()->undoStack()->undoText().contains("Camera path 1"));
        // Ctrl+Space replays it through the recorded camera: the view is the clip's at t = 0.
        action("actionReplayCameraPath")->trigger();
        QVERIFY(m_window->animationControls()->isPlaying());
        QCOMPARE(doc()->animation(), clips);
        QVERIFY(m_window->viewport()->lookThrough() != kNoNode);
        m_window->animationControls()->pause();
        doc()->undoStack()->undo();
        QCOMPARE(int(doc()->scene().animations.size()), clips);
        QCOMPARE(doc()->animation(), -1);
        QCOMPARE(clipEntries().size(), clips + 1);
    }
};

int main(int argc, char** argv)
{
    lucent::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    AnimationPlaybackTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "AnimationPlaybackTest.moc"
