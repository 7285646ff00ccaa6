// Autosave and crash recovery on the real editor window (Xvfb + llvmpipe): edits reach this
// editor's recovery slot, saving / undoing to clean / New / Open / closing remove it, slots of
// dead editors are found and restore as a modified document under the original file name,
// slots of running editors are left alone, and a broken slot is an error, never a crash.
#include "Autosave.h"
#include "MainWindow.h"
#include "ImageDecodeQueue.h"
#include "SurfaceFormat.h"
#include "TestScenes.h"
#include "commands/RenameNodeCommand.h"
#include "commands/SetTransformCommand.h"
#include "document/DefaultScene.h"
#include "io/GltfExporter.h"
#include "io/GltfImporter.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <functional>
#include <memory>
#include <unistd.h>

using namespace lucent;

class AutosaveTest : public QObject
{
    Q_OBJECT
private:
    std::unique_ptr<MainWindow> m_window;
    QTemporaryDir m_dir;

    Document* doc() const { return m_window->document(); }
    /// The document's scene once the textures of the last load are decoded (they arrive after it).
    const Scene& loadedScene() const
    {
        m_window->imageDecodeQueue()->waitForDone();
        return doc()->scene();
    }
    Autosave* autosave() const { return m_window->autosave(); }
    QString ownSidecar() const
    {
        return QFileInfo(autosave()->slotPath()).dir().filePath(
            QFileInfo(autosave()->slotPath()).completeBaseName() + QStringLiteral(".json"));
    }

    void rename(const char* from, const char* to)
    {
        doc()->undoStack()->push(
            new RenameNodeCommand(doc(), test::findNode(doc()->scene(), from), to));
    }

    /// A pid no process has now.
    static qint64 deadPid(qint64 from = 999999)
    {
        qint64 pid = from;
        while (QFileInfo::exists(QStringLiteral("/proc/%1").arg(pid)))
            ++pid;
        return pid;
    }

    /// The default scene with a rename and a move: what a crashed session was editing.
    static Scene editedScene()
    {
        Scene s = makeDefaultScene();
        Node* box = s.node(test::findNode(s, "Blue box"));
        box->name = "Crate";
        box->transform.translation = glm::vec3(0.5f, 1.5f, -2.0f);
        return s;
    }

    /// A slot as a crashed editor `pid` left it, written with the exporter as Autosave does.
    /// Extra sidecar fields (bootId, startTime) come from `meta`.
    static QString writeSlot(qint64 pid, const Scene& scene, const QString& originalPath,
                             const QDateTime& savedAt, QJsonObject meta = {})
    {
        QDir().mkpath(Autosave::recoveryDirectory());
        const QDir dir(Autosave::recoveryDirectory());
        const QString glb = dir.filePath(QString::number(pid) + QStringLiteral(".glb"));
        const std::string error = GltfExporter::save(scene, QFile::encodeName(glb).toStdString());
        if (!error.empty()) {
            qWarning("%s", error.c_str());
            return {};
        }
        meta.insert(QStringLiteral("format"), 1);
        meta.insert(QStringLiteral("filePath"), originalPath);
        meta.insert(QStringLiteral("savedAt"), savedAt.toUTC().toString(Qt::ISODateWithMs));
        QFile json(dir.filePath(QString::number(pid) + QStringLiteral(".json")));
        if (!json.open(QIODevice::WriteOnly))
            return {};
        json.write(QJsonDocument(meta).toJson());
        return glb;
    }

    static bool slotExists(const QString& glb)
    {
        return QFile::exists(glb) ||
               QFile::exists(glb.left(glb.size() - 4) + QStringLiteral(".json"));
    }

    /// Answers the next QMessageBox with the button `pick` chooses; returns its text.
    std::shared_ptr<QString> answerBox(QTimer& timer,
                                       std::function<QAbstractButton*(QMessageBox*)> pick)
    {
        auto shown = std::make_shared<QString>();
        connect(&timer, &QTimer::timeout, this, [shown, pick] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                *shown = box->text();
                if (QAbstractButton* button = pick(box))
                    button->click();
            }
        });
        timer.start(50);
        return shown;
    }
    static QAbstractButton* acceptButton(QMessageBox* box)
    {
        for (QAbstractButton* b : box->buttons())
            if (box->buttonRole(b) == QMessageBox::AcceptRole)
                return b;
        return nullptr;
    }

private slots:
    void initTestCase()
    {
        // Settings and the recovery folder go to a throw-away test location, never the user's.
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_widgets_autosave"));
        QVERIFY(m_dir.isValid());
        QVERIFY(Autosave::recoveryDirectory().startsWith(
            QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
    }
    void init()
    {
        QSettings().clear();
        QDir(Autosave::recoveryDirectory()).removeRecursively();
        m_window = std::make_unique<MainWindow>();
        m_window->setInteractive(false);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }
    void cleanup()
    {
        m_window.reset();
        QDir(Autosave::recoveryDirectory()).removeRecursively();
    }

    void cleanDocumentWritesNothing()
    {
        QCOMPARE(autosave()->interval(), Autosave::kDefaultIntervalMs);
        QVERIFY(!autosave()->isActive());
        QVERIFY(autosave()->saveNow());
        QVERIFY(!QFile::exists(autosave()->slotPath()));
        // One slot per running editor, named by its pid.
        QCOMPARE(QFileInfo(autosave()->slotPath()).fileName(),
                 QString::number(QCoreApplication::applicationPid()) + QStringLiteral(".glb"));
        QCOMPARE(QFileInfo(autosave()->slotPath()).absolutePath(),
                 QFileInfo(Autosave::recoveryDirectory()).absoluteFilePath());
    }

    void editIsAutosavedOnTheTimer()
    {
        autosave()->setInterval(20);
        QSignalSpy saved(autosave(), &Autosave::saved);
        rename("Blue box", "Crate");
        QVERIFY(autosave()->isActive());
        QTRY_COMPARE(saved.count(), 1);
        QVERIFY(QFile::exists(autosave()->slotPath()));
        const ImportResult back =
            GltfImporter::load(QFile::encodeName(autosave()->slotPath()).toStdString());
        QVERIFY2(back.ok, back.error.c_str());
        QVERIFY(back.scene.equivalent(doc()->scene()));

        QFile json(ownSidecar());
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonObject meta = QJsonDocument::fromJson(json.readAll()).object();
        QVERIFY(meta.contains(QStringLiteral("filePath")));
        QVERIFY(meta.value(QStringLiteral("filePath")).toString().isEmpty()); // never saved
        const QDateTime at = QDateTime::fromString(meta.value(QStringLiteral("savedAt")).toString(),
                                                   Qt::ISODateWithMs);
        QVERIFY(at.isValid());
        QVERIFY(std::abs(at.secsTo(QDateTime::currentDateTimeUtc())) < 60);

        // Nothing new, nothing written; every further edit is written again, a rename too
        // (it does not move Document::version()).
        QTest::qWait(150);
        QCOMPARE(saved.count(), 1);
        rename("Crate", "Box");
        QTRY_COMPARE(saved.count(), 2);
        Transform t;
        t.translation = glm::vec3(3.0f, 0.0f, 0.0f);
        doc()->undoStack()->push(
            new SetTransformCommand(doc(), test::findNode(doc()->scene(), "Box"), t));
        QTRY_COMPARE(saved.count(), 3);
        const ImportResult again =
            GltfImporter::load(QFile::encodeName(autosave()->slotPath()).toStdString());
        QVERIFY(again.ok && again.scene.equivalent(doc()->scene()));
        // Our own slot is never someone else's orphan.
        QVERIFY(Autosave::orphanedSlots().isEmpty());
    }

    void slotGoesAfterSave()
    {
        rename("Blue box", "Crate");
        QVERIFY(autosave()->saveNow());
        QVERIFY(QFile::exists(autosave()->slotPath()));
        QVERIFY(QFile::exists(ownSidecar()));
        QVERIFY(m_window->saveFile(m_dir.filePath(QStringLiteral("saved.glb"))));
        QVERIFY(!QFile::exists(autosave()->slotPath()));
        QVERIFY(!QFile::exists(ownSidecar()));
        QVERIFY(!autosave()->isActive());
        // The next edit after the save starts over, and knows the file now.
        rename("Crate", "Box");
        QVERIFY(autosave()->saveNow());
        QCOMPARE(Autosave::readSlot(autosave()->slotPath()).originalPath,
                 QFileInfo(m_dir.filePath(QStringLiteral("saved.glb"))).absoluteFilePath());
    }

    void slotGoesWhenUndoneToClean()
    {
        rename("Blue box", "Crate");
        QVERIFY(autosave()->saveNow());
        QVERIFY(QFile::exists(autosave()->slotPath()));
        doc()->undoStack()->undo();
        QVERIFY(!doc()->isModified());
        QVERIFY(!slotExists(autosave()->slotPath()));
        QVERIFY(!autosave()->isActive());
        doc()->undoStack()->redo();
        QVERIFY(autosave()->isActive());
        QVERIFY(autosave()->saveNow());
        QVERIFY(QFile::exists(autosave()->slotPath()));
    }

    void slotGoesOnNewOpenCloseAndExit()
    {
        const QString slot = autosave()->slotPath();
        rename("Blue box", "Crate");
        QVERIFY(autosave()->saveNow());
        m_window->newDocument();
        QVERIFY(!slotExists(slot));

        const QString path = m_dir.filePath(QStringLiteral("other.glb"));
        QVERIFY(m_window->saveFile(path));
        rename("Blue box", "Crate");
        QVERIFY(autosave()->saveNow());
        QVERIFY(m_window->openFile(path));
        QVERIFY(!slotExists(slot));

        rename("Blue box", "Crate");
        QVERIFY(autosave()->saveNow());
        QVERIFY(m_window->close()); // non-interactive: the changes are discarded
        QVERIFY(!slotExists(slot));

        // Destroyed without a close (an orderly exit all the same): no slot left behind.
        m_window->show();
        rename("Crate", "Box");
        QVERIFY(autosave()->saveNow());
        QVERIFY(QFile::exists(slot));
        m_window.reset();
        QVERIFY(!slotExists(slot));
        m_window = std::make_unique<MainWindow>(); // for cleanup()
        m_window->setInteractive(false);
    }

    void recoveredImportKeepsTheNameItCameFrom()
    {
        // An OBJ import, edited, never saved as glTF: its slot remembers where it came from.
        const QString obj = m_dir.filePath(QStringLiteral("part.obj"));
        QFile f(obj);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("o Part\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        f.close();
        QVERIFY(m_window->openFile(obj));
        QVERIFY(doc()->filePath().isEmpty());
        QCOMPARE(doc()->importedFrom(), QFileInfo(obj).absoluteFilePath());
        const NodeId part = doc()->scene().roots.front();
        doc()->undoStack()->push(new RenameNodeCommand(doc(), part, "Renamed"));
        QVERIFY(autosave()->saveNow());
        const RecoverySlot slot = Autosave::readSlot(autosave()->slotPath());
        QCOMPARE(slot.originalPath, QString());
        QCOMPARE(slot.importedFrom, QFileInfo(obj).absoluteFilePath());

        // Restored (as after a crash: the slot copied to a dead editor's name): named after the
        // OBJ, not "Untitled"; still no save target.
        const QDir recovery = QFileInfo(slot.scenePath).dir();
        const QString orphan = recovery.filePath(QString::number(deadPid()) + QStringLiteral(".glb"));
        QVERIFY(QFile::copy(slot.scenePath, orphan));
        QVERIFY(QFile::copy(ownSidecar(), recovery.filePath(QString::number(deadPid()) + QStringLiteral(".json"))));
        m_window->newDocument();
        QVERIFY2(m_window->restoreRecovery(orphan), qPrintable(m_window->lastError()));
        QCOMPARE(doc()->importedFrom(), QFileInfo(obj).absoluteFilePath());
        QVERIFY(doc()->filePath().isEmpty());
        QVERIFY(doc()->isModified());
        QVERIFY2(m_window->windowTitle().startsWith(QStringLiteral("part.obj")), qPrintable(m_window->windowTitle()));
        QVERIFY(test::findNode(doc()->scene(), "Renamed") != kNoNode);
    }

    void orphanedSlotRestoresModifiedUnderOriginalName()
    {
        const Scene crashed = editedScene();
        const QString original = m_dir.filePath(QStringLiteral("project.gltf"));
        const QString orphan = writeSlot(deadPid(), crashed, original,
                                         QDateTime::currentDateTimeUtc().addSecs(-300));
        QVERIFY(!orphan.isEmpty());
        QCOMPARE(Autosave::orphanedSlots(), QStringList{orphan});
        QCOMPARE(Autosave::readSlot(orphan).originalPath, original);

        QVERIFY2(m_window->restoreRecovery(orphan), qPrintable(m_window->lastError()));
        QVERIFY(loadedScene().equivalent(crashed));
        QCOMPARE(doc()->filePath(), original);
        QVERIFY(doc()->isModified());
        QVERIFY(m_window->isWindowModified());
        QCOMPARE(m_window->windowTitle(), QStringLiteral("project.gltf[*] - Lucent"));
        QCOMPARE(doc()->undoStack()->count(), 0); // the restore is not an undoable step
        // This editor took the work over: its own slot holds it, the orphan is gone.
        QVERIFY(!slotExists(orphan));
        QVERIFY(QFile::exists(autosave()->slotPath()));
        QVERIFY(Autosave::orphanedSlots().isEmpty());

        // Save writes back to the original file.
        QVERIFY(m_window->save());
        QVERIFY(QFile::exists(original));
        QVERIFY(!doc()->isModified());
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(!QFile::exists(autosave()->slotPath()));
        const ImportResult saved = GltfImporter::load(QFile::encodeName(original).toStdString());
        QVERIFY2(saved.ok, saved.error.c_str());
        QVERIFY(saved.scene.equivalent(crashed));
    }

    void untitledOrphanRestoresUntitled()
    {
        const QString orphan =
            writeSlot(deadPid(), editedScene(), QString(), QDateTime::currentDateTimeUtc());
        QVERIFY(m_window->restoreRecovery(orphan));
        QVERIFY(doc()->filePath().isEmpty());
        QVERIFY(doc()->isModified());
        QCOMPARE(m_window->windowTitle(), QStringLiteral("Untitled[*] - Lucent"));
    }

    void slotsOfRunningEditorsAreNotOffered()
    {
        const QDateTime now = QDateTime::currentDateTimeUtc();
        // Our own pid, and our parent's (the test runner: alive, and not us).
        QVERIFY(!writeSlot(QCoreApplication::applicationPid(), editedScene(), {}, now).isEmpty());
        const qint64 parent = ::getppid();
        QVERIFY(!writeSlot(parent, editedScene(), {}, now).isEmpty());
        QVERIFY(Autosave::orphanedSlots().isEmpty());

        // A live pid with another boot's id, or another start time, is a reused pid: orphaned.
        QJsonObject otherBoot;
        otherBoot.insert(QStringLiteral("bootId"), QStringLiteral("not-this-boot"));
        const QString rebooted = writeSlot(parent, editedScene(), {}, now, otherBoot);
        QCOMPARE(Autosave::orphanedSlots(), QStringList{rebooted});
        QJsonObject otherStart;
        otherStart.insert(QStringLiteral("startTime"), QStringLiteral("1"));
        const QString reused = writeSlot(parent, editedScene(), {}, now, otherStart);
        QCOMPARE(Autosave::orphanedSlots(), QStringList{reused});

        // What Autosave itself records about a running editor keeps the slot its own.
        Autosave::removeSlot(reused);
        rename("Blue box", "Crate");
        QVERIFY(autosave()->saveNow());
        QVERIFY(Autosave::orphanedSlots().isEmpty());
    }

    void orphanUnderOurOwnPidIsOfferedNotDeleted()
    {
        // Before a reboot an editor with our pid crashed: its slot has our name.
        QJsonObject otherBoot;
        otherBoot.insert(QStringLiteral("bootId"), QStringLiteral("not-this-boot"));
        const Scene crashed = editedScene();
        const QString original = m_dir.filePath(QStringLiteral("before-reboot.glb"));
        const QString orphan = writeSlot(QCoreApplication::applicationPid(), crashed, original,
                                         QDateTime::currentDateTimeUtc(), otherBoot);
        QCOMPARE(orphan, autosave()->slotPath());
        QCOMPARE(Autosave::orphanedSlots(), QStringList{orphan});
        // Going modified and back to clean discards only what this editor wrote.
        rename("Blue box", "Box");
        doc()->undoStack()->undo();
        QVERIFY(QFile::exists(orphan));
        QVERIFY(m_window->restoreRecovery(orphan));
        QVERIFY(loadedScene().equivalent(crashed));
        QCOMPARE(doc()->filePath(), original);
        // Taken over in place: the file is this editor's slot now, no longer an orphan.
        QVERIFY(QFile::exists(orphan));
        QVERIFY(Autosave::orphanedSlots().isEmpty());
    }

    void newestOrphanComesFirst()
    {
        const qint64 older = deadPid(), newer = deadPid(older + 1);
        const QDateTime now = QDateTime::currentDateTimeUtc();
        const QString a = writeSlot(older, editedScene(), QStringLiteral("/a.gltf"), now.addSecs(-60));
        const QString b = writeSlot(newer, editedScene(), QStringLiteral("/b.gltf"), now);
        // Not slots: another name, and an interrupted write's temporary.
        QFile::copy(a, QDir(Autosave::recoveryDirectory()).filePath(QStringLiteral("notes.glb")));
        const QString temporary =
            QDir(Autosave::recoveryDirectory()).filePath(QStringLiteral(".%1.glb.AbC123").arg(older));
        QFile::copy(a, temporary);
        QCOMPARE(Autosave::orphanedSlots(), (QStringList{b, a}));
        // Removing a slot takes its temporaries with it.
        Autosave::removeSlot(a);
        QVERIFY(!QFile::exists(temporary));
        QCOMPARE(Autosave::orphanedSlots(), QStringList{b});
    }

    void brokenSlotReportsAndKeepsDocument()
    {
        rename("Blue box", "Crate");
        const Scene before = doc()->scene();
        const quint64 version = doc()->version();
        const int steps = doc()->undoStack()->count();
        QSignalSpy errors(m_window.get(), &MainWindow::errorReported);

        // Garbage under a slot's name, with a valid sidecar.
        const QString garbage = writeSlot(deadPid(), editedScene(), QStringLiteral("/x.gltf"),
                                          QDateTime::currentDateTimeUtc());
        {
            QFile f(garbage);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(QByteArray(200, '\x7f'));
        }
        // A real slot cut short, as a full disk might leave it (without the atomic write).
        const QString truncated = writeSlot(deadPid(QFileInfo(garbage).completeBaseName().toLongLong() + 1),
                                            editedScene(), QStringLiteral("/y.gltf"),
                                            QDateTime::currentDateTimeUtc());
        {
            QFile f(truncated);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.resize(f.size() / 2));
        }
        int expectedErrors = 0;
        for (const QString& slot : {garbage, truncated}) {
            QVERIFY(!m_window->restoreRecovery(slot));
            QCOMPARE(errors.count(), ++expectedErrors);
            QVERIFY2(m_window->lastError().contains(QFileInfo(slot).fileName()),
                     qPrintable(m_window->lastError()));
            QVERIFY(doc()->scene() == before);
            QCOMPARE(doc()->version(), version);
            QCOMPARE(doc()->undoStack()->count(), steps);
            QVERIFY(doc()->filePath().isEmpty());
            QVERIFY(doc()->isModified());
            QVERIFY(QFile::exists(slot)); // kept: it may be the only copy
        }
    }

    void offerRecoveryAsksAndRestores()
    {
        const Scene crashed = editedScene();
        const QString original = m_dir.filePath(QStringLiteral("asked.gltf"));
        const QString orphan =
            writeSlot(deadPid(), crashed, original, QDateTime::currentDateTimeUtc());
        QVERIFY(!m_window->offerRecovery()); // non-interactive: no question, nothing touched
        QVERIFY(QFile::exists(orphan));
        QVERIFY(!doc()->isModified());

        m_window->setInteractive(true);
        QTimer timer;
        const auto shown = answerBox(timer, &AutosaveTest::acceptButton);
        const bool restored = m_window->offerRecovery();
        timer.stop();
        m_window->setInteractive(false);
        QVERIFY(restored);
        QVERIFY2(shown->contains(QStringLiteral("closed unexpectedly")), qPrintable(*shown));
        QVERIFY2(shown->contains(QStringLiteral("asked.gltf")), qPrintable(*shown));
        QVERIFY(loadedScene().equivalent(crashed));
        QCOMPARE(doc()->filePath(), original);
        QVERIFY(doc()->isModified());
    }

    void offerRecoveryDiscardDeletesSlot()
    {
        const QString orphan =
            writeSlot(deadPid(), editedScene(), QString(), QDateTime::currentDateTimeUtc());
        const Scene before = doc()->scene();
        m_window->setInteractive(true);
        QTimer timer;
        const auto shown = answerBox(timer, [](QMessageBox* box) {
            return box->button(QMessageBox::Discard);
        });
        const bool restored = m_window->offerRecovery();
        timer.stop();
        m_window->setInteractive(false);
        QVERIFY(!restored);
        QVERIFY2(shown->contains(QStringLiteral("Untitled")), qPrintable(*shown));
        QVERIFY(!slotExists(orphan));
        QVERIFY(doc()->scene() == before);
        QVERIFY(!doc()->isModified());
        QVERIFY(Autosave::orphanedSlots().isEmpty());
    }

    void failedAutosaveIsReportedAndRetried()
    {
        // A file where the recovery folder should be: the folder cannot be made.
        QDir(Autosave::recoveryDirectory()).removeRecursively();
        QDir().mkpath(QFileInfo(Autosave::recoveryDirectory()).absolutePath());
        {
            QFile blocker(Autosave::recoveryDirectory());
            QVERIFY(blocker.open(QIODevice::WriteOnly));
        }
        QSignalSpy failed(autosave(), &Autosave::failed);
        rename("Blue box", "Crate");
        QVERIFY(!autosave()->saveNow());
        QCOMPARE(failed.count(), 1);
        QVERIFY(!autosave()->lastError().isEmpty());
        QVERIFY(doc()->isModified()); // the document does not notice
        QVERIFY(QFile::remove(Autosave::recoveryDirectory()));
        QVERIFY(autosave()->saveNow()); // nothing new, but the failed write is still owed
        QVERIFY(QFile::exists(autosave()->slotPath()));
        QVERIFY(autosave()->lastError().isEmpty());
    }
};

int main(int argc, char** argv)
{
    // As the editor does: the GL format before the application object.
    lucent::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    AutosaveTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "AutosaveTest.moc"
