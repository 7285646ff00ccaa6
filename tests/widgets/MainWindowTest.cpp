// The whole editor window on a real GL context (Xvfb + llvmpipe): docks and layout
// persistence, undo through the Edit menu's actions, file errors that leave the document alone,
// saving and reopening, other formats opened as imports, drops, picking and a gizmo drag driven
// by mouse events.
#include "MainWindow.h"
#include "GltfpackOptimizer.h"
#include "RenderFeatures.h"
#include "Renderer.h"
#include "CameraController.h"
#include "ImageDecodeQueue.h"
#include "InspectorDock.h"
#include "OutlinerDock.h"
#include "OutlinerModel.h"
#include "Picker.h"
#include "RecentFiles.h"
#include "SessionSpinBox.h"
#include "SurfaceFormat.h"
#include "TestScenes.h"
#include "Viewport.h"
#include "commands/SetRenderSettingsCommand.h"

#include <glm/gtc/matrix_transform.hpp>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QOpenGLContext>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeView>
#include <QUndoView>
#include <QUrl>

#include <memory>

using namespace lucent;

class MainWindowTest : public QObject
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
    NodeId node(const char* name) const { return test::findNode(doc()->scene(), name); }

    std::unique_ptr<MainWindow> showWindow()
    {
        auto w = std::make_unique<MainWindow>();
        w->setInteractive(false);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get()))
            qWarning("window not exposed");
        return w;
    }
    QString writeFile(const QString& name, const QByteArray& bytes)
    {
        QFile f(m_dir.filePath(name));
        if (!f.open(QIODevice::WriteOnly))
            return {};
        f.write(bytes);
        return f.fileName();
    }
    SessionSpinBox* spin(const char* name) const
    {
        return m_window->inspectorDock()->findChild<SessionSpinBox*>(name);
    }

private slots:
    void initTestCase()
    {
        // Settings go to a throw-away test location, never the user's.
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("LucentTests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_widgets_mainwindow"));
        QVERIFY(m_dir.isValid());
    }
    void init()
    {
        QSettings().clear();
        m_window = showWindow();
    }
    void cleanup() { m_window.reset(); }

    void opensWithEveryDockAndRenders()
    {
        for (const char* name : {"outlinerDock", "inspectorDock", "undoDock"}) {
            auto* dock = m_window->findChild<QDockWidget*>(name);
            QVERIFY2(dock, name);
            QVERIFY2(dock->isVisible(), name);
            QVERIFY(m_window->findChild<QAction*>(QStringLiteral("toggle_") + name));
        }
        QVERIFY(m_window->undoDock()->findChild<QUndoView*>());
        QCOMPARE(m_window->centralWidget(), static_cast<QWidget*>(m_window->viewport()));
        QSignalSpy frames(m_window->viewport(), &Viewport::frameRendered);
        m_window->viewport()->update();
        QVERIFY(frames.wait(20000));
        QVERIFY2(m_window->viewport()->renderer(),
                 qPrintable(m_window->viewport()->rendererError()));
        QVERIFY(frames.last().at(1).toInt() > 0);      // draw calls
        QVERIFY(frames.last().at(2).toLongLong() > 0); // triangles
        QVERIFY(!m_window->findChild<QLabel*>("triangleLabel")->text().isEmpty());
        QVERIFY(m_window->findChild<QLabel*>("nodeCountLabel")
                    ->text()
                    .contains(QString::number(doc()->scene().nodes.size())));
        QCOMPARE(m_window->windowTitle(), QStringLiteral("Untitled[*] - Lucent"));
    }

    void statusBarNamesTheActiveGlPaths()
    {
        auto* label = m_window->findChild<QLabel*>(QStringLiteral("glPathsLabel"));
        QVERIFY(label);
        QSignalSpy frames(m_window->viewport(), &Viewport::frameRendered);
        m_window->viewport()->update();
        QVERIFY(frames.wait(20000));
        const Renderer* renderer = m_window->viewport()->renderer();
        QVERIFY2(renderer, qPrintable(m_window->viewport()->rendererError()));
        QVERIFY(label->isVisible());
        const GlCapabilities& caps = renderer->capabilities();
        const QString active = QString::fromStdString(RenderFeatures::activeSummary(caps));
        QCOMPARE(label->text(), active.isEmpty() ? QStringLiteral("GL paths: none (fallbacks)")
                                                 : QStringLiteral("GL paths: ") + active);
        // Exactly the active paths are named; the tooltip gives every path with its state.
        const QStringList named = label->text().section(QStringLiteral(": "), 1).split(QStringLiteral(", "));
        for (const RenderFeature& path : RenderFeatures::optionalPaths(caps)) {
            const QString id = QString::fromStdString(path.id);
            QCOMPARE(named.contains(id), path.state == RenderFeature::State::Active);
            QVERIFY2(label->toolTip().contains(id + QStringLiteral(": ") +
                                               QString::fromLatin1(RenderFeatures::stateName(path.state))),
                     qPrintable(id));
        }
        // The capabilities themselves, not only the list: the layered cube-shadow path is used
        // wherever the GL has it (llvmpipe does), conservative voxelization where it has that.
        QCOMPARE(named.contains(QStringLiteral("GL_ARB_shader_viewport_layer_array")), caps.viewportLayerArray);
        QCOMPARE(named.contains(QStringLiteral("GL_NV_conservative_raster")), caps.conservativeRaster);
    }

    void layoutRoundTrips()
    {
        m_window->inspectorDock()->hide();
        m_window->saveLayout();
        auto second = showWindow();
        QVERIFY(!second->inspectorDock()->isVisible());
        QVERIFY(second->outlinerDock()->isVisible());
        QVERIFY(second->undoDock()->isVisible());
        // Closing saves too.
        second->undoDock()->hide();
        QVERIFY(second->close());
        second.reset();
        auto third = showWindow();
        QVERIFY(!third->undoDock()->isVisible());
        QVERIFY(!third->inspectorDock()->isVisible());
        // Reset Layout brings every dock back.
        third->findChild<QAction*>("actionResetLayout")->trigger();
        QVERIFY(third->inspectorDock()->isVisible());
        QVERIFY(third->undoDock()->isVisible());
        QVERIFY(!third->inspectorDock()->isFloating());
    }

    void bvhDockOpensByShortcutAndKeepsItsPlace()
    {
        auto* dock = m_window->findChild<QDockWidget*>("bvhDock");
        QVERIFY(dock);
        QVERIFY(!dock->isVisible()); // hidden until asked for
        QAction* toggle = m_window->findChild<QAction*>("toggle_bvhDock");
        QVERIFY(toggle);
        QCOMPARE(toggle->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B));
        toggle->trigger();
        QVERIFY(dock->isVisible());
        QCOMPARE(m_window->dockWidgetArea(dock), Qt::BottomDockWidgetArea);
        m_window->saveLayout();
        auto second = showWindow();
        QVERIFY(second->findChild<QDockWidget*>("bvhDock")->isVisible());
        second->findChild<QAction*>("actionResetLayout")->trigger();
        QVERIFY(!second->findChild<QDockWidget*>("bvhDock")->isVisible());
        QVERIFY(!second->findChild<QDockWidget*>("bvhDock")->isFloating());
    }

    void undoActionUndoesInspectorEdit()
    {
        const NodeId box = node("Blue box");
        doc()->setSelectedNode(box);
        const Transform before = doc()->scene().node(box)->transform;
        SessionSpinBox* x = spin("translationX");
        QVERIFY(x);
        x->setValue(-2.5);
        emit x->editingFinished();
        QCOMPARE(doc()->scene().node(box)->transform.translation.x, -2.5f);
        QVERIFY(m_window->isWindowModified());
        QAction* undo = m_window->undoAction();
        QVERIFY(undo->isEnabled());
        undo->trigger();
        QVERIFY(doc()->scene().node(box)->transform == before);
        QVERIFY(std::abs(x->value() - before.translation.x) < 1e-4);
        QVERIFY(!m_window->isWindowModified());
    }

    void malformedFileReportsAndKeepsDocument()
    {
        const QString garbage = writeFile(QStringLiteral("garbage.gltf"),
                                          QByteArray("{ this is not json \x01\x02", 22));
        // An edit first, so "unchanged" covers the undo history too.
        SessionSpinBox* y = nullptr;
        doc()->setSelectedNode(node("Gold sphere"));
        y = spin("translationY");
        y->setValue(2.0);
        emit y->editingFinished();
        const Scene before = doc()->scene();
        const quint64 version = doc()->version();
        const int steps = doc()->undoStack()->count();
        QSignalSpy errors(m_window.get(), &MainWindow::errorReported);

        QVERIFY(!m_window->openFile(garbage));
        QCOMPARE(errors.count(), 1);
        QVERIFY(m_window->lastError().contains(QStringLiteral("garbage.gltf")));
        QVERIFY(doc()->scene() == before);
        QCOMPARE(doc()->version(), version);
        QCOMPARE(doc()->undoStack()->count(), steps);
        QVERIFY(doc()->filePath().isEmpty());
        QVERIFY(!m_window->openFile(m_dir.filePath(QStringLiteral("missing.glb"))));
        QCOMPARE(errors.count(), 2);
        QVERIFY(doc()->scene() == before);
    }

    void malformedFileShowsMessageBox()
    {
        const QString garbage = writeFile(QStringLiteral("broken.glb"), QByteArray(64, '\x7f'));
        m_window->setInteractive(true);
        const Scene before = doc()->scene();
        QString shown;
        // The box is modal: close it from a timer once it is up.
        QTimer closer;
        connect(&closer, &QTimer::timeout, this, [&] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                shown = box->text();
                box->accept();
            }
        });
        closer.start(50);
        QVERIFY(!m_window->openFile(garbage));
        closer.stop();
        QVERIFY2(shown.contains(QStringLiteral("broken.glb")), qPrintable(shown));
        QVERIFY(doc()->scene() == before);
        m_window->setInteractive(false);
    }

    void renameMoveUndoTwiceRestores()
    {
        const Scene original = doc()->scene();
        const NodeId pillar = node("Marble pillar");
        OutlinerModel* model = m_window->outlinerDock()->model();
        QVERIFY(model->setData(model->indexOf(pillar), QStringLiteral("Column")));
        QCOMPARE(doc()->scene().node(pillar)->name, std::string("Column"));
        doc()->setSelectedNode(pillar);
        SessionSpinBox* z = spin("translationZ");
        z->setValue(1.25);
        emit z->editingFinished();
        QCOMPARE(doc()->scene().node(pillar)->transform.translation.z, 1.25f);
        QCOMPARE(doc()->undoStack()->count(), 2);
        m_window->undoAction()->trigger();
        m_window->undoAction()->trigger();
        QVERIFY(doc()->scene() == original);
        QVERIFY(!m_window->undoAction()->isEnabled());
        m_window->redoAction()->trigger();
        QCOMPARE(doc()->scene().node(pillar)->name, std::string("Column"));
    }

    void deleteAndDuplicateActions()
    {
        QVERIFY(!m_window->deleteAction()->isEnabled()); // nothing selected
        const std::size_t count = doc()->scene().nodes.size();
        doc()->setSelectedNode(node("Props"));
        QVERIFY(m_window->duplicateAction()->isEnabled());
        m_window->duplicateAction()->trigger();
        QCOMPARE(doc()->scene().nodes.size(), count + 5);
        QCOMPARE(doc()->selectedNode(), node("Props (copy)")); // the copy is selected
        m_window->deleteAction()->trigger();
        QCOMPARE(doc()->scene().nodes.size(), count);
        QCOMPARE(doc()->selectedNode(), kNoNode);
        QVERIFY(!m_window->deleteAction()->isEnabled());
    }

    void clickPicksNode()
    {
        Viewport* vp = m_window->viewport();
        const NodeId sphere = node("Gold sphere");
        QPointF px;
        QVERIFY(vp->projection().project(glm::vec3(doc()->scene().worldMatrix(sphere)[3]), &px));
        QVERIFY(vp->rect().contains(px.toPoint()));
        QTest::mouseClick(vp, Qt::LeftButton, {}, px.toPoint());
        QCOMPARE(doc()->selectedNode(), sphere);
        // The outliner follows.
        QTreeView* tree = m_window->outlinerDock()->treeView();
        QCOMPARE(m_window->outlinerDock()->model()->nodeAt(tree->currentIndex()), sphere);
        // Empty space clears the selection: find a pixel whose ray hits nothing.
        QPoint empty(-1, -1);
        const ScreenProjection view = vp->projection();
        for (int y = 1; y < vp->height() && empty.x() < 0; y += 16)
            for (int x = 1; x < vp->width() && empty.x() < 0; x += 16)
                if (!Picker::pick(vp->renderScene(), view.ray(QPointF(x, y))).hit())
                    empty = QPoint(x, y);
        if (empty.x() < 0)
            QSKIP("the scene covers the whole view");
        QTest::mouseClick(vp, Qt::LeftButton, {}, empty);
        QCOMPARE(doc()->selectedNode(), kNoNode);
    }

    void gizmoDragWithMouseIsOneUndoStep()
    {
        Viewport* vp = m_window->viewport();
        const NodeId box = node("Blue box");
        doc()->setSelectedNode(box);
        QTest::keyClick(vp, Qt::Key_W); // translate mode
        QCOMPARE(vp->gizmo().mode(), Gizmo::Mode::Translate);
        const ScreenProjection view = vp->projection();
        const glm::vec3 origin = glm::vec3(doc()->scene().worldMatrix(box)[3]);
        const float L = view.worldPerPixel(origin) * Gizmo::kScreenSize;
        QPointF start, end;
        QVERIFY(view.project(origin + glm::vec3(L * 0.7f, 0, 0), &start));
        QVERIFY(view.project(origin + glm::vec3(L * 0.7f + 0.8f, 0, 0), &end));
        const int steps = doc()->undoStack()->count();
        QTest::mousePress(vp, Qt::LeftButton, {}, start.toPoint());
        QVERIFY(vp->gizmo().isDragging());
        for (int i = 1; i <= 10; ++i)
            QTest::mouseMove(vp, (start + (end - start) * (i / 10.0)).toPoint());
        QTest::mouseRelease(vp, Qt::LeftButton, {}, end.toPoint());
        QVERIFY(!vp->gizmo().isDragging());
        QCOMPARE(doc()->undoStack()->count(), steps + 1);
        QCOMPARE(doc()->selectedNode(), box); // a drag does not pick
        const glm::vec3 moved = glm::vec3(doc()->scene().worldMatrix(box)[3]) - origin;
        QVERIFY2(std::abs(moved.x - 0.8f) < 0.05f && std::abs(moved.y) < 1e-4f &&
                     std::abs(moved.z) < 1e-4f,
                 qPrintable(QString("%1 %2 %3").arg(moved.x).arg(moved.y).arg(moved.z)));
        m_window->undoAction()->trigger();
        QVERIFY(glm::length(glm::vec3(doc()->scene().worldMatrix(box)[3]) - origin) < 1e-5f);
    }

    void gltfpackOptimizesAndOpensTheCopy()
    {
        if (GltfpackOptimizer::program().isEmpty()) {
            if (qEnvironmentVariableIsSet("CI"))
                QFAIL("gltfpack is not installed (scripts/install-deps.sh installs it)");
            QSKIP("gltfpack is not installed");
        }
        const QString path = m_dir.filePath("pack-me.glb");
        QVERIFY2(m_window->saveFile(path), qPrintable(m_window->lastError()));
        QVERIFY(m_window->openFile(path));
        const Scene original = loadedScene();
        QVERIFY(GltfpackOptimizer::worthOffering(path, original));
        auto* action = m_window->findChild<QAction*>("actionOptimizeGltfpack");
        QVERIFY(action && action->isEnabled());

        QVERIFY2(m_window->optimizeWithGltfpack(), qPrintable(m_window->lastError()));
        const QString packed = GltfpackOptimizer::outputPath(path);
        QCOMPARE(doc()->filePath(), QFileInfo(packed).absoluteFilePath());
        QVERIFY(QFile::exists(path)); // the original stays
        const Scene& optimized = loadedScene();
        QCOMPARE(optimized.worldTriangleCount(), original.worldTriangleCount());
        // Named nodes and materials are kept (-kn -km), so the outliner still reads the same.
        for (NodeId id : original.depthFirst())
            if (original.node(id)->mesh >= 0)
                QVERIFY2(test::findNode(optimized, original.node(id)->name.c_str()) != kNoNode,
                         original.node(id)->name.c_str());
        QCOMPARE(optimized.materials.size(), original.materials.size());
        QVERIFY(!GltfpackOptimizer::worthOffering(packed, optimized)); // not offered again
    }

    void viewAndRenderSettingsComeBackWithTheFile()
    {
        // The user moved the camera and changed a setting, saved, and opens the file later.
        m_window->viewport()->grabFramebuffer();
        CameraController& camera = m_window->viewport()->cameraController();
        camera.look(120.0f, -40.0f);
        camera.dolly(3.0f);
        const RenderCamera before = camera.camera();
        QVERIFY(m_window->viewport()->renderer());
        RenderSettings settings = doc()->scene().editor.render;
        settings.exposure = 1.75f; // an undoable edit of the document, as the Render tab makes it
        doc()->undoStack()->push(new SetRenderSettingsCommand(doc(), settings));
        const QString path = m_dir.filePath("view.gltf");
        QVERIFY2(m_window->saveFile(path), qPrintable(m_window->lastError()));
        QVERIFY(!doc()->isModified()); // the view is written too, which is not an edit

        m_window->newDocument();
        m_window->viewport()->grabFramebuffer();
        QVERIFY(m_window->viewport()->cameraController().camera().view != before.view);
        QCOMPARE(m_window->viewport()->renderer()->settings().exposure, 1.0f);
        QVERIFY(m_window->openFile(path));
        m_window->viewport()->grabFramebuffer();
        const RenderCamera after = m_window->viewport()->cameraController().camera();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                QVERIFY2(std::abs(after.view[c][r] - before.view[c][r]) < 1e-4f,
                         qPrintable(QString("view[%1][%2]: %3 vs %4").arg(c).arg(r).arg(after.view[c][r]).arg(before.view[c][r])));
        QCOMPARE(after.yfov, before.yfov);
        QCOMPARE(m_window->viewport()->renderer()->settings().exposure, 1.75f);
    }

    void texturesArriveAfterTheSceneOpens()
    {
        // The default scene has a checker texture: saved, reopened, its image decodes in the
        // background. The scene is there at once (geometry, no pixels), then the texture.
        const QString path = m_dir.filePath("textured.glb");
        QVERIFY2(m_window->saveFile(path), qPrintable(m_window->lastError()));
        QVERIFY(m_window->openFile(path));
        const Scene& scene = doc()->scene();
        QVERIFY(!scene.images.empty());
        QVERIFY(scene.worldTriangleCount() > 0);
        QCOMPARE(m_window->imageDecodeQueue()->total(), int(scene.images.size()));
        QVERIFY(scene.images[0].encoded && !scene.images[0].pixels);
        auto* bar = m_window->findChild<QProgressBar*>("textureProgress");
        QVERIFY(bar && !bar->isHidden());
        QSignalSpy textures(doc(), &Document::changed);
        m_window->imageDecodeQueue()->waitForDone();
        QVERIFY(scene.images[0].pixels && scene.images[0].pixels->width > 0);
        QCOMPARE(m_window->imageDecodeQueue()->remaining(), 0);
        QVERIFY(bar->isHidden());
        bool announced = false;
        for (const QList<QVariant>& args : textures)
            announced |= (args.at(0).toUInt() & ChangeTextures) != 0;
        QVERIFY(announced);
        // Derived data, not an edit: nothing to undo, nothing unsaved.
        QVERIFY(!doc()->isModified());
        QCOMPARE(doc()->undoStack()->count(), 0);
        // The viewport's GPU scene picked the texture up.
        m_window->viewport()->grabFramebuffer();
        QCOMPARE(int(m_window->viewport()->renderScene().textures.size()), int(scene.textures.size()));
        QVERIFY(m_window->viewport()->renderScene().textures[0].data != nullptr);
    }

    void flyCameraSlidesAlongWallsWithCollision()
    {
        // In the default room: flying forward and left from its middle ends in the back-left
        // corner, a collision radius off both walls (inner faces at x = -4 and z = -4); with
        // collision off the camera leaves the room.
        Viewport* vp = m_window->viewport();
        auto* toggle = m_window->findChild<QAction*>("cameraCollision");
        QVERIFY(toggle && toggle->isCheckable());
        toggle->setChecked(true);
        auto fly = [&] {
            CameraController& cam = vp->cameraController();
            RenderCamera start = cam.camera();
            start.view = glm::lookAt(glm::vec3(-2, 3, 0), glm::vec3(-2, 3, -1), glm::vec3(0, 1, 0));
            cam.setCamera(start, 6.0f);
            cam.setHeld(CameraController::Forward, true);
            cam.setHeld(CameraController::Left, true);
            for (int i = 0; i < 200; ++i)
                cam.advance(0.05f);
            cam.releaseAll();
            return cam.position();
        };
        const glm::vec3 stopped = fly();
        const float r = vp->collisionRadius();
        QVERIFY2(std::abs(stopped.x - (-4.0f + r)) < 1e-3f && std::abs(stopped.z - (-4.0f + r)) < 1e-3f,
                 qPrintable(QString("%1 %2 (radius %3)").arg(stopped.x).arg(stopped.z).arg(r)));
        QVERIFY2(std::abs(stopped.y - 3.0f) < 1e-4f, qPrintable(QString::number(stopped.y)));
        toggle->setChecked(false);
        QVERIFY(!vp->cameraCollision());
        const glm::vec3 free = fly();
        QVERIFY(free.x < -5.0f && free.z < -5.0f);
        toggle->setChecked(true);
        QVERIFY(QSettings().value("viewport/cameraCollision").toBool());
    }

    void specularGlossinessRoughnessDerivedInTheBackground()
    {
        // The default scene saved as .gltf, its first material turned spec-gloss with the
        // checker as specular-glossiness texture: the derived roughness image arrives with the
        // checker's decode, not as an edit.
        const QString path = m_dir.filePath("specgloss.gltf");
        QVERIFY2(m_window->saveFile(path), qPrintable(m_window->lastError()));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        file.close();
        QJsonArray materials = json["materials"].toArray();
        QVERIFY(!materials.isEmpty() && !json["textures"].toArray().isEmpty());
        QJsonObject material = materials[0].toObject();
        QJsonObject sg{{"glossinessFactor", 0.5},
                       {"specularGlossinessTexture", QJsonObject{{"index", 0}}}};
        material["extensions"] = QJsonObject{{"KHR_materials_pbrSpecularGlossiness", sg}};
        materials[0] = material;
        json["materials"] = materials;
        QJsonArray used = json["extensionsUsed"].toArray();
        used.append("KHR_materials_pbrSpecularGlossiness");
        json["extensionsUsed"] = used;
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(json).toJson());
        file.close();

        QVERIFY(m_window->openFile(path));
        const Scene& scene = doc()->scene();
        const int derived = scene.materials[0].metallicRoughnessTexture.texture;
        QVERIFY(derived >= 0);
        const int image = scene.textures[std::size_t(derived)].image;
        QVERIFY(scene.images[std::size_t(image)].derived && !scene.images[std::size_t(image)].pixels);
        m_window->imageDecodeQueue()->waitForDone();
        const auto& source = scene.images[std::size_t(scene.images[std::size_t(image)].derived->source)].pixels;
        const auto& pixels = scene.images[std::size_t(image)].pixels;
        QVERIFY(source && pixels);
        QCOMPARE(pixels->width, source->width);
        QCOMPARE(pixels->height, source->height);
        // An opaque checker has glossiness 1 everywhere: roughness 1 - 0.5 * 1.
        QCOMPARE(int(pixels->rgba[1]), 128);
        QVERIFY(!doc()->isModified());
        QCOMPARE(doc()->undoStack()->count(), 0);
    }

    void saveAndReopen()
    {
        const QString path = m_dir.filePath(QStringLiteral("saved.gltf"));
        doc()->setSelectedNode(node("Blue box"));
        spin("scaleY")->setValue(2.0);
        emit spin("scaleY")->editingFinished();
        QVERIFY(m_window->isWindowModified());
        const Scene edited = doc()->scene();
        QVERIFY2(m_window->saveFile(path), qPrintable(m_window->lastError()));
        QVERIFY(QFile::exists(path));
        QVERIFY(!doc()->isModified());
        QVERIFY(!m_window->isWindowModified());
        QCOMPARE(m_window->windowTitle(), QStringLiteral("saved.gltf[*] - Lucent"));
        QCOMPARE(m_window->recentFiles()->files().value(0), QFileInfo(path).absoluteFilePath());

        m_window->newDocument();
        QVERIFY(doc()->filePath().isEmpty());
        QVERIFY(m_window->openFile(path));
        QCOMPARE(doc()->filePath(), QFileInfo(path).absoluteFilePath());
        QVERIFY(loadedScene().equivalent(edited));
        // Saving somewhere unwritable reports and keeps the file name.
        QVERIFY(!m_window->saveFile(QStringLiteral("/nonexistent-dir/x.gltf")));
        QCOMPARE(doc()->filePath(), QFileInfo(path).absoluteFilePath());
    }

    void dropOpensSceneFile()
    {
        const QString path = m_dir.filePath(QStringLiteral("dropped.glb"));
        QVERIFY(m_window->saveFile(path));
        m_window->newDocument();
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(path)});
        const QPointF at(m_window->width() / 2.0, m_window->height() / 2.0);
        QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window.get(), &drop);
        QTRY_COMPARE(doc()->filePath(), QFileInfo(path).absoluteFilePath());

        QMimeData text;
        text.setUrls({QUrl::fromLocalFile(m_dir.filePath(QStringLiteral("notes.txt")))});
        QDragEnterEvent refused(at.toPoint(), Qt::CopyAction, &text, Qt::LeftButton,
                                Qt::NoModifier);
        refused.ignore();
        QApplication::sendEvent(m_window.get(), &refused);
        QVERIFY(!refused.isAccepted());
    }

    void opensOtherFormatsAsImports()
    {
        const QString source = QStringLiteral("/usr/share/assimp/models/OBJ/box.obj");
        if (!QFile::exists(source))
            QSKIP("assimp's sample models not present");
        // A copy in a folder of its own, so "nothing written beside it" can be checked.
        QVERIFY(QDir(m_dir.path()).mkpath(QStringLiteral("obj")));
        const QString obj = m_dir.filePath(QStringLiteral("obj/box.obj"));
        QFile::remove(obj);
        QVERIFY(QFile::copy(source, obj));
        const QDir folder = QFileInfo(obj).dir();
        const QStringList before = folder.entryList(QDir::Files);

        QVERIFY2(m_window->openFile(obj), qPrintable(m_window->lastError()));
        QCOMPARE(m_window->viewport()->renderScene().triangleCount(), std::size_t(12));
        // Named after the file, but the file is no save target.
        QCOMPARE(m_window->windowTitle(), QStringLiteral("box.obj[*] - Lucent"));
        QVERIFY(doc()->filePath().isEmpty());
        QCOMPARE(doc()->importedFrom(), QFileInfo(obj).absoluteFilePath());
        QCOMPARE(m_window->suggestedSavePath(),
                 folder.absoluteFilePath(QStringLiteral("box.gltf")));
        QCOMPARE(m_window->recentFiles()->files().value(0), QFileInfo(obj).absoluteFilePath());

        // Save is Save As: without anyone to ask, nothing is written.
        m_window->findChild<QAction*>("actionSave")->trigger();
        QCOMPARE(folder.entryList(QDir::Files), before);
        // Interactively, the dialog offers box.gltf beside the .obj.
        m_window->setInteractive(true);
        QString offered;
        QTimer closer;
        connect(&closer, &QTimer::timeout, this, [&] {
            if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                offered = dialog->selectedFiles().value(0);
                dialog->reject();
            }
        });
        closer.start(50);
        QVERIFY(!m_window->save());
        closer.stop();
        m_window->setInteractive(false);
        QCOMPARE(QFileInfo(offered).fileName(), QStringLiteral("box.gltf"));
        QCOMPARE(folder.entryList(QDir::Files), before);

        // Saved as glTF, the saved file is the document's from then on.
        const QString gltf = folder.absoluteFilePath(QStringLiteral("box.gltf"));
        QVERIFY2(m_window->saveFile(gltf), qPrintable(m_window->lastError()));
        QCOMPARE(doc()->filePath(), gltf);
        QCOMPARE(m_window->windowTitle(), QStringLiteral("box.gltf[*] - Lucent"));
        // A new document forgets the import.
        m_window->newDocument();
        QVERIFY(doc()->importedFrom().isEmpty());

        // Dropped, an .obj opens too.
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(obj)});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton,
                              Qt::NoModifier);
        QApplication::sendEvent(m_window.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_window.get(), &drop);
        QTRY_COMPARE(doc()->importedFrom(), QFileInfo(obj).absoluteFilePath());
    }

    void viewportSurvivesNewContext()
    {
        // Moving the GL widget to another window destroys its context: the renderer must be
        // released with it and rebuilt in the new one.
        Viewport* vp = m_window->viewport();
        QSignalSpy frames(vp, &Viewport::frameRendered);
        vp->update();
        QVERIFY(frames.wait(20000));
        QVERIFY(vp->context());
        QSignalSpy contextGone(vp->context(), &QOpenGLContext::aboutToBeDestroyed);
        QWidget* taken = m_window->takeCentralWidget();
        QCOMPARE(taken, static_cast<QWidget*>(vp));
        QWidget holder;
        holder.resize(400, 300);
        vp->setParent(&holder);
        vp->resize(400, 300);
        holder.show();
        QVERIFY(QTest::qWaitForWindowExposed(&holder));
        frames.clear();
        vp->update();
        QVERIFY(frames.wait(20000));
        QCOMPARE(contextGone.count(), 1);
        QVERIFY2(vp->renderer(), qPrintable(vp->rendererError()));
        QVERIFY(frames.last().at(2).toLongLong() > 0);
        m_window->setCentralWidget(vp);
        frames.clear();
        vp->update();
        QVERIFY(frames.wait(20000));
        QVERIFY(vp->renderer());
    }

    void opensSharedScene()
    {
        const QString path = QStringLiteral(LUCENT_SCENES_DIR "/flight-helmet/FlightHelmet.gltf");
        if (!QFile::exists(path))
            QSKIP("shared scenes not present");
        QVERIFY2(m_window->openFile(path), qPrintable(m_window->lastError()));
        QCOMPARE(m_window->windowTitle(), QStringLiteral("FlightHelmet.gltf[*] - Lucent"));
        QSignalSpy frames(m_window->viewport(), &Viewport::frameRendered);
        m_window->viewport()->update();
        QVERIFY(frames.wait(30000));
        QVERIFY(frames.last().at(2).toLongLong() > 90000);
        // F frames the whole scene with nothing selected: the helmet fills the view.
        QTest::keyClick(m_window->viewport(), Qt::Key_F);
        const NodeId picked = m_window->viewport()->pickAt(
            QPointF(m_window->viewport()->width() / 2.0, m_window->viewport()->height() / 2.0));
        QVERIFY(picked != kNoNode);
    }
};

int main(int argc, char** argv)
{
    // As the editor does: the GL format before the application object.
    lucent::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "MainWindowTest.moc"
