#include "MainWindow.h"

#include "AnimationControls.h"
#include "CameraPathRecorder.h"
#include "Autosave.h"
#include "BvhDock.h"
#include "ChartsDock.h"
#include "GlPathsLabel.h"
#include "GltfpackOptimizer.h"
#include "ImageDecodeQueue.h"
#include "InspectorDock.h"
#include "MemoryReportDialog.h"
#include "OutlinerDock.h"
#include "PathTraceDock.h"
#include "VoxelGridDock.h"
#include "RecentFiles.h"
#include "SceneLoadTask.h"
#include "TimelineDock.h"
#include "VideoExportController.h"
#include "Renderer.h"
#include "Viewport.h"
#include "commands/DeleteNodeCommand.h"
#include "commands/DuplicateNodeCommand.h"
#include "commands/SetRenderSettingsCommand.h"
#include "document/DefaultScene.h"
#include "io/AssimpImporter.h"
#include "io/GltfExporter.h"
#include "io/SceneImporter.h"

#include <QAction>
#include <QSignalBlocker>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QTreeView>
#include <QUndoView>

namespace lucent {

namespace {
// Bump when the dock set changes, so an old saved layout is ignored rather than misapplied.
constexpr int kLayoutVersion = 1;
const char* const kGeometryKey = "mainWindow/geometry";
const char* const kStateKey = "mainWindow/state";
const char* const kDirectoryKey = "mainWindow/lastDirectory";

/// What GltfExporter writes, so what the document may keep as its file.
bool isGltfPath(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("gltf") || suffix == QLatin1String("glb");
}
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_document(new Document(this)),
      m_viewport(new Viewport(m_document, this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setCentralWidget(m_viewport);
    setAcceptDrops(true);
    setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
    resize(1280, 800);

    createDocks();
    createActions();
    createMenus();
    createStatusBar();

    connect(m_document, &Document::modifiedChanged, this, &QWidget::setWindowModified);
    connect(m_document, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(m_document, &Document::sceneReset, this, &MainWindow::updateTitle);
    connect(m_document, &Document::sceneReset, this, &MainWindow::updateNodeCount);
    connect(m_document, &Document::structureChanged, this, &MainWindow::updateNodeCount);
    connect(m_document, &Document::selectionChanged, this, &MainWindow::updateEditActions);
    connect(m_document, &Document::sceneReset, this, &MainWindow::updateEditActions);
    // The renderer starts inside initializeGL: report after it returns, not inside it.
    connect(
        m_viewport, &Viewport::rendererFailed, this,
        [this](const QString& message) { reportError(tr("Renderer Error"), message); },
        Qt::QueuedConnection);

    resetLayout();
    restoreLayout();
    m_document->reset(makeDefaultScene(), QString());
    updateTitle();

    m_autosave = new Autosave(m_document, this);
    m_imageQueue = new ImageDecodeQueue(m_document, this);
    connect(m_imageQueue, &ImageDecodeQueue::progress, this, [this](int done, int total) {
        m_textureProgress->setRange(0, std::max(total, 1));
        m_textureProgress->setValue(done);
        m_textureProgress->setVisible(done < total);
    });
    connect(m_imageQueue, &ImageDecodeQueue::warning, this, [this](const QString& text) {
        qWarning("%s", qPrintable(text));
        statusBar()->showMessage(text, 8000);
    });
    // Not a message box: a full disk would bring one up every interval. The next tick retries.
    connect(m_autosave, &Autosave::failed, this, [this](const QString& message) {
        qWarning("%s", qPrintable(message));
        statusBar()->showMessage(message, 10000);
    });
}

MainWindow::~MainWindow() = default;

// ---- construction ----------------------------------------------------------------------------

void MainWindow::createDocks()
{
    m_outliner = new OutlinerDock(m_document, this);
    m_inspector = new InspectorDock(m_document, this);
    m_undoDock = new QDockWidget(tr("Undo History"), this);
    m_undoDock->setObjectName(QStringLiteral("undoDock"));
    m_undoView = new QUndoView(m_document->undoStack(), m_undoDock);
    m_undoView->setObjectName(QStringLiteral("undoView"));
    m_undoView->setEmptyLabel(tr("<original>"));
    m_undoDock->setWidget(m_undoView);
    // Files dropped on the tree should open, not be refused as foreign node drags.
    m_outliner->treeView()->viewport()->installEventFilter(this);
    // Hidden until asked for: it keeps both cores busy while shown.
    m_pathTraceDock = new PathTraceDock(m_viewport, m_document, this);
    // Hidden until asked for too: it builds trees and traces heat images while shown.
    m_bvhDock = new BvhDock(m_viewport, m_document, this);
    m_voxelGridDock = new VoxelGridDock(m_viewport, m_document, this);
    // Idle until Measure: the bench runs in a child process only then.
    m_chartsDock = new ChartsDock(m_viewport, m_document, this);
}

void MainWindow::createActions()
{
    m_new = new QAction(tr("&New"), this);
    m_new->setObjectName(QStringLiteral("actionNew"));
    m_new->setShortcut(QKeySequence::New);
    m_new->setStatusTip(tr("Start over with the default scene"));
    connect(m_new, &QAction::triggered, this, &MainWindow::newDocument);

    m_open = new QAction(tr("&Open..."), this);
    m_open->setObjectName(QStringLiteral("actionOpen"));
    m_open->setShortcut(QKeySequence::Open);
    m_open->setStatusTip(tr("Open a glTF scene or import another 3D format"));
    connect(m_open, &QAction::triggered, this, &MainWindow::open);

    m_save = new QAction(tr("&Save"), this);
    m_save->setObjectName(QStringLiteral("actionSave"));
    m_save->setShortcut(QKeySequence::Save);
    connect(m_save, &QAction::triggered, this, &MainWindow::save);

    m_saveAs = new QAction(tr("Save &As..."), this);
    m_saveAs->setObjectName(QStringLiteral("actionSaveAs"));
    m_saveAs->setShortcut(QKeySequence::SaveAs);
    connect(m_saveAs, &QAction::triggered, this, &MainWindow::saveAs);
    m_optimize = new QAction(tr("Optimize with &gltfpack..."), this);
    m_optimize->setObjectName(QStringLiteral("actionOptimizeGltfpack"));
    m_optimize->setStatusTip(tr("Reorder and merge the file's meshes for faster drawing (gltfpack); "
                                "writes NAME.packed.glb beside it and opens that"));
    m_optimize->setEnabled(false);
    connect(m_optimize, &QAction::triggered, this, &MainWindow::optimizeWithGltfpack);
    connect(m_document, &Document::filePathChanged, this, [this](const QString& path) {
        const QString suffix = QFileInfo(path).suffix().toLower();
        m_optimize->setEnabled(!GltfpackOptimizer::program().isEmpty() &&
                               (suffix == QLatin1String("gltf") || suffix == QLatin1String("glb")));
    });

    m_quit = new QAction(tr("&Quit"), this);
    m_quit->setObjectName(QStringLiteral("actionQuit"));
    m_quit->setShortcut(QKeySequence::Quit);
    m_quit->setMenuRole(QAction::QuitRole);
    connect(m_quit, &QAction::triggered, this, &QWidget::close);

    QUndoStack* stack = m_document->undoStack();
    m_undo = stack->createUndoAction(this, tr("&Undo"));
    m_undo->setObjectName(QStringLiteral("actionUndo"));
    m_undo->setShortcut(QKeySequence::Undo);
    m_redo = stack->createRedoAction(this, tr("&Redo"));
    m_redo->setObjectName(QStringLiteral("actionRedo"));
    m_redo->setShortcut(QKeySequence::Redo);

    m_delete = new QAction(tr("&Delete"), this);
    m_delete->setObjectName(QStringLiteral("actionDelete"));
    m_delete->setShortcut(QKeySequence::Delete);
    m_delete->setStatusTip(tr("Delete the selected node and its children"));
    connect(m_delete, &QAction::triggered, this, &MainWindow::deleteSelected);

    m_duplicate = new QAction(tr("D&uplicate"), this);
    m_duplicate->setObjectName(QStringLiteral("actionDuplicate"));
    m_duplicate->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    m_duplicate->setStatusTip(tr("Copy the selected node and its children"));
    connect(m_duplicate, &QAction::triggered, this, &MainWindow::duplicateSelected);

    m_resetLayout = new QAction(tr("&Reset Layout"), this);
    m_resetLayout->setObjectName(QStringLiteral("actionResetLayout"));
    connect(m_resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);

    // Node actions also in the outliner's context menu.
    QTreeView* tree = m_outliner->treeView();
    tree->setContextMenuPolicy(Qt::ActionsContextMenu);
    tree->addActions({m_duplicate, m_delete});
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_new);
    file->addAction(m_open);
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recent = new RecentFiles(m_recentMenu, this);
    connect(m_recent, &RecentFiles::openRequested, this, &MainWindow::openFile);
    file->addSeparator();
    file->addAction(m_save);
    file->addAction(m_saveAs);
    file->addSeparator();
    m_videoExport = new VideoExportController(this);
    file->addAction(m_videoExport->action());
    file->addAction(m_optimize);
    file->addSeparator();
    file->addAction(m_quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undo);
    edit->addAction(m_redo);
    edit->addSeparator();
    edit->addAction(m_duplicate);
    edit->addAction(m_delete);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : {static_cast<QDockWidget*>(m_outliner), static_cast<QDockWidget*>(m_inspector),
                              m_undoDock, static_cast<QDockWidget*>(m_pathTraceDock),
                              static_cast<QDockWidget*>(m_bvhDock)}) {
        QAction* toggle = dock->toggleViewAction();
        toggle->setObjectName(QStringLiteral("toggle_") + dock->objectName());
        view->addAction(toggle);
    }
    m_pathTraceDock->toggleViewAction()->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    m_bvhDock->toggleViewAction()->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B));
    QAction* voxelToggle = m_voxelGridDock->toggleViewAction();
    voxelToggle->setObjectName(QStringLiteral("toggle_voxelGridDock"));
    voxelToggle->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V));
    view->addAction(voxelToggle);
    QAction* chartsToggle = m_chartsDock->toggleViewAction();
    chartsToggle->setObjectName(QStringLiteral("toggle_chartsDock"));
    view->addAction(chartsToggle);
    QAction* dockSeparator = view->addSeparator();
    // The fly camera slides along walls instead of passing through them (remembered).
    QAction* collision = view->addAction(tr("Camera &Collision"));
    collision->setObjectName(QStringLiteral("cameraCollision"));
    collision->setCheckable(true);
    collision->setChecked(QSettings().value(QStringLiteral("viewport/cameraCollision"), true).toBool());
    m_viewport->setCameraCollision(collision->isChecked());
    connect(collision, &QAction::toggled, this, [this](bool on) {
        m_viewport->setCameraCollision(on);
        QSettings().setValue(QStringLiteral("viewport/cameraCollision"), on);
    });
    // The renderer's pass timings over the viewport (Dear ImGui), remembered like the collision.
    QAction* passTimings = view->addAction(tr("&Pass Timings"));
    passTimings->setObjectName(QStringLiteral("passTimings"));
    passTimings->setCheckable(true);
    passTimings->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
    passTimings->setChecked(QSettings().value(QStringLiteral("viewport/passTimings"), false).toBool());
    m_viewport->setPassTimingsShown(passTimings->isChecked());
    connect(passTimings, &QAction::toggled, this, [this](bool on) {
        m_viewport->setPassTimingsShown(on);
        QSettings().setValue(QStringLiteral("viewport/passTimings"), on);
    });
    // Render settings the View menu switches: the document's (undoable, saved with the file, also
    // in the inspector's Render tab). An action pushes a SetRenderSettingsCommand and shows the
    // document's value, after an undo or a load too.
    auto renderToggle = [this, view](const QString& text, const QString& name, const QKeySequence& key,
                                     bool RenderSettings::*field) {
        QAction* action = view->addAction(text);
        action->setObjectName(name);
        action->setCheckable(true);
        action->setShortcut(key);
        auto follow = [this, action, field] {
            const QSignalBlocker block(action);
            action->setChecked(m_document->scene().editor.render.*field);
        };
        follow();
        connect(m_document, &Document::renderSettingsChanged, action, follow);
        connect(m_document, &Document::sceneReset, action, follow);
        connect(action, &QAction::toggled, this, [this, field](bool on) {
            RenderSettings settings = m_document->scene().editor.render;
            settings.*field = on;
            m_document->undoStack()->push(new SetRenderSettingsCommand(m_document, settings));
        });
    };
    // VXGI: off by default, slow on software GL.
    renderToggle(tr("&Global Illumination (VXGI)"), QStringLiteral("globalIllumination"),
                 QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G), &RenderSettings::vxgi);
    // Ray-traced shadows: the BVH is built when first turned on.
    renderToggle(tr("Ray-&Traced Shadows"), QStringLiteral("rayTracedShadows"),
                 QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T), &RenderSettings::rayTracedShadows);
    // Bloom: a display effect (EXR and the metrics read the image before it).
    renderToggle(tr("&Bloom"), QStringLiteral("bloom"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L),
                 &RenderSettings::bloom);
    view->addAction(m_resetLayout);

    m_animationMenu = menuBar()->addMenu(tr("&Animation"));
    m_animationMenu->setObjectName(QStringLiteral("animationMenu"));
    m_animationControls = new AnimationControls(m_document, m_animationMenu, this);
    m_cameraRecorder = new CameraPathRecorder(m_document, m_viewport, this);
    // Ctrl+R captures at the timeline's frame rate: a sample per frame the export will render.
    m_cameraRecorder->setSampleRate(m_animationControls->frameRate());
    connect(m_animationControls, &AnimationControls::settingsChanged, m_cameraRecorder,
            [this] { m_cameraRecorder->setSampleRate(m_animationControls->frameRate()); });
    m_animationControls->addMenuAction(m_cameraRecorder->action());
    // Ctrl+Space: the latest clip that animates a camera, played from its start, seen through
    // that camera (the mouse takes the view back).
    QAction* replay = new QAction(tr("Re&play Camera Path"), this);
    replay->setObjectName(QStringLiteral("actionReplayCameraPath"));
    replay->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Space));
    connect(replay, &QAction::triggered, this, [this] {
        const Scene& scene = m_document->scene();
        for (int i = int(scene.animations.size()) - 1; i >= 0; --i)
            for (const AnimationChannel& ch : scene.animations[std::size_t(i)].channels)
                if (const Node* n = scene.node(ch.node); n && n->camera >= 0) {
                    m_animationControls->pause();
                    m_document->setAnimation(i);
                    m_document->setAnimationTime(0.0);
                    m_viewport->setLookThrough(n->id);
                    m_animationControls->play();
                    return;
                }
        statusBar()->showMessage(tr("No camera path to replay: record one with Ctrl+R"), 8000);
    });
    m_animationControls->addMenuAction(replay);

    m_timelineDock = new TimelineDock(m_document, m_animationControls, m_viewport, this);
    QAction* timelineToggle = m_timelineDock->toggleViewAction();
    timelineToggle->setObjectName(QStringLiteral("toggle_timelineDock"));
    timelineToggle->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    view->insertAction(dockSeparator, timelineToggle);
    // In the Animation menu, K keys the camera wherever the focus is, not only in the dock.
    m_animationControls->addMenuAction(m_timelineDock->addKeyAction());
    connect(m_timelineDock, &TimelineDock::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });
    connect(m_cameraRecorder, &CameraPathRecorder::statusTextChanged, this,
            [this](const QString& text) { statusBar()->showMessage(text, 8000); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Controls"), this, [this] {
        QMessageBox::information(
            this, tr("Viewport Controls"),
            tr("<p><b>Select:</b> left click. <b>Frame selection:</b> F.</p>"
               "<p><b>Fly:</b> hold the right mouse button and move the mouse; W/A/S/D move, "
               "Space rises, C sinks, Shift is faster, the wheel changes the speed; with View &gt; "
               "Camera Collision the camera slides along walls.</p>"
               "<p><b>Orbit:</b> middle drag or Alt + left drag. <b>Dolly:</b> mouse wheel.</p>"
               "<p><b>Gizmo:</b> W translate, E rotate, R scale; drag a handle.</p>"
               "<p><b>Animation:</b> P plays or pauses, Shift+P rewinds.</p>"));
    });
    // One non-modal dialog, kept for the window's life: it follows the viewport's frames.
    QAction* memory = help->addAction(tr("&Memory Report..."), this, [this] {
        auto* dialog = findChild<MemoryReportDialog*>();
        if (!dialog)
            dialog = new MemoryReportDialog(m_viewport, this);
        dialog->refresh();
        dialog->show();
        dialog->raise();
    });
    memory->setObjectName(QStringLiteral("actionMemoryReport"));
    help->addAction(tr("&About Lucent"), this, [this] {
        QMessageBox::about(this, tr("About Lucent"),
                           tr("<p><b>Lucent</b> %1</p><p>A glTF 2.0 scene editor.</p>")
                               .arg(QCoreApplication::applicationVersion()));
    });
}

void MainWindow::createStatusBar()
{
    auto addLabel = [this](const QString& name) {
        auto* label = new QLabel(this);
        label->setObjectName(name);
        label->setContentsMargins(6, 0, 6, 0);
        statusBar()->addPermanentWidget(label);
        return label;
    };
    // Textures still decoding after a load; hidden when none are left.
    m_textureProgress = new QProgressBar(this);
    m_textureProgress->setObjectName(QStringLiteral("textureProgress"));
    m_textureProgress->setFormat(tr("Textures %v/%m"));
    m_textureProgress->setMaximumWidth(160);
    m_textureProgress->setVisible(false);
    statusBar()->addPermanentWidget(m_textureProgress);
    m_frameLabel = addLabel(QStringLiteral("frameTimeLabel"));
    m_drawCallLabel = addLabel(QStringLiteral("drawCallLabel"));
    m_triangleLabel = addLabel(QStringLiteral("triangleLabel"));
    m_nodeLabel = addLabel(QStringLiteral("nodeCountLabel"));
    statusBar()->addPermanentWidget(new GlPathsLabel(m_viewport, this));
    // Before the statistics: it changes width every tick, and the left end moves the least.
    m_animationLabel = new QLabel(this);
    m_animationLabel->setObjectName(QStringLiteral("animationLabel"));
    m_animationLabel->setContentsMargins(6, 0, 6, 0);
    m_animationLabel->hide();
    statusBar()->insertPermanentWidget(0, m_animationLabel);
    connect(m_animationControls, &AnimationControls::statusTextChanged, this,
            [this](const QString& text) {
                m_animationLabel->setText(text);
                m_animationLabel->setVisible(!text.isEmpty());
            });
    connect(m_viewport, &Viewport::frameRendered, this,
            [this](double ms, int drawCalls, qint64 triangles) {
                const QLocale locale;
                m_frameLabel->setText(tr("Frame: %1 ms").arg(locale.toString(ms, 'f', 1)));
                m_drawCallLabel->setText(tr("Draw calls: %1").arg(locale.toString(drawCalls)));
                m_triangleLabel->setText(tr("Triangles: %1").arg(locale.toString(triangles)));
            });
    updateNodeCount();
}

// ---- state shown in the window ---------------------------------------------------------------

QString MainWindow::displayName() const
{
    // An imported file names the document although Save does not write to it.
    QString path = m_document->filePath();
    if (path.isEmpty())
        path = m_document->importedFrom();
    return path.isEmpty() ? tr("Untitled") : QFileInfo(path).fileName();
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] - Lucent").arg(displayName()));
    setWindowModified(m_document->isModified());
}

void MainWindow::updateEditActions()
{
    const bool selected = m_document->scene().node(m_document->selectedNode()) != nullptr;
    m_delete->setEnabled(selected);
    m_duplicate->setEnabled(selected);
}

void MainWindow::updateNodeCount()
{
    m_nodeLabel->setText(
        tr("Nodes: %1").arg(QLocale().toString(qulonglong(m_document->scene().nodes.size()))));
}

void MainWindow::reportError(const QString& title, const QString& message)
{
    m_lastError = message;
    emit errorReported(message);
    if (m_interactive)
        QMessageBox::critical(this, title, message);
    else
        statusBar()->showMessage(message, 5000);
}

// ---- edit ------------------------------------------------------------------------------------

void MainWindow::deleteSelected()
{
    const NodeId id = m_document->selectedNode();
    if (m_document->scene().node(id))
        m_document->undoStack()->push(new DeleteNodeCommand(m_document, id));
}

void MainWindow::duplicateSelected()
{
    const NodeId id = m_document->selectedNode();
    if (m_document->scene().node(id))
        m_document->undoStack()->push(new DuplicateNodeCommand(m_document, id));
}

// ---- files -----------------------------------------------------------------------------------

bool MainWindow::maybeSave()
{
    if (!m_document->isModified() || !m_interactive)
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved Changes"),
        tr("\"%1\" has been modified.\nDo you want to save your changes?").arg(displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newDocument()
{
    if (m_loading || !maybeSave())
        return;
    m_document->reset(makeDefaultScene(), QString());
}

void MainWindow::open()
{
    if (m_loading || !maybeSave())
        return;
    QSettings settings;
    const QString start =
        settings
            .value(QLatin1String(kDirectoryKey),
                   QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
            .toString();
    const QString filter = QString::fromStdString(SceneImporter::fileFilter()) +
                           QStringLiteral(";;") + tr("All files (*)");
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Scene"), start, filter);
    if (path.isEmpty())
        return;
    settings.setValue(QLatin1String(kDirectoryKey), QFileInfo(path).absolutePath());
    loadFile(path);
}

bool MainWindow::openFile(const QString& path)
{
    if (m_loading || !maybeSave())
        return false;
    return loadFile(path);
}

bool MainWindow::loadFile(const QString& path)
{
    m_loading = true;
    std::optional<ImportResult> result = SceneLoadTask::run(this, path);
    m_loading = false;
    const QString name = QFileInfo(path).fileName();
    if (!result) {
        statusBar()->showMessage(tr("Opening \"%1\" was cancelled.").arg(name), 5000);
        return false;
    }
    if (!result->ok) {
        // The document is untouched: the import went into its own ImportResult.
        reportError(tr("Open Failed"), tr("Could not open \"%1\":\n%2")
                                           .arg(QDir::toNativeSeparators(path),
                                                QString::fromStdString(result->error)));
        if (!QFileInfo::exists(path))
            m_recent->remove(path);
        return false;
    }
    // Another format is read, never written: the first Save asks for a glTF name beside it.
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (isGltfPath(path))
        m_document->reset(std::move(result->scene), absolute);
    else
        m_document->reset(std::move(result->scene), QString(), absolute);
    m_recent->add(path); // imports too: Open Recent re-imports them
    if (const int clip = m_document->scene().editor.animation; clip >= 0)
        m_document->setAnimation(clip); // the clip shown when it was saved
    offerGltfpack(path);
    for (const std::string& warning : result->warnings)
        qWarning("%s: %s", qPrintable(name), warning.c_str());
    if (result->warnings.empty())
        statusBar()->showMessage(tr("Opened \"%1\".").arg(name), 5000);
    else
        statusBar()->showMessage(tr("Opened \"%1\" (warnings: %2). The first: %3")
                                     .arg(name)
                                     .arg(result->warnings.size())
                                     .arg(QString::fromStdString(result->warnings.front())),
                                 15000);
    return true;
}

void MainWindow::offerGltfpack(const QString& path)
{
    // Asked once per file, and never again once the user says so.
    static const char* kOfferKey = "gltfpack/offer";
    if (!m_interactive || !QSettings().value(QLatin1String(kOfferKey), true).toBool() ||
        !GltfpackOptimizer::worthOffering(path, m_document->scene()))
        return;
    // After the load has returned: the question must not block the open itself.
    QTimer::singleShot(0, this, [this, path] {
        if (m_document->filePath() != QFileInfo(path).absoluteFilePath())
            return;
        QMessageBox box(QMessageBox::Question, tr("Optimize Scene"),
                        tr("gltfpack can reorder and merge the meshes of \"%1\" so it draws faster. "
                           "It writes \"%2\" beside it and opens that; the original stays as it is.")
                            .arg(QFileInfo(path).fileName(), QFileInfo(GltfpackOptimizer::outputPath(path)).fileName()),
                        QMessageBox::Yes | QMessageBox::No, this);
        box.setDefaultButton(QMessageBox::No);
        auto* never = new QCheckBox(tr("Do not ask again"), &box);
        box.setCheckBox(never);
        const bool yes = box.exec() == QMessageBox::Yes;
        if (never->isChecked())
            QSettings().setValue(QLatin1String(kOfferKey), false);
        if (yes)
            optimizeWithGltfpack();
    });
}

bool MainWindow::optimizeWithGltfpack()
{
    const QString path = m_document->filePath();
    if (path.isEmpty() || !maybeSave())
        return false;
    QString error;
    const QString out = GltfpackOptimizer::run(m_interactive ? this : nullptr, path, &error);
    if (out.isEmpty()) {
        reportError(tr("Optimize Failed"), error);
        return false;
    }
    return loadFile(out);
}

bool MainWindow::save()
{
    if (m_document->filePath().isEmpty())
        return saveAs();
    return saveFile(m_document->filePath());
}

QString MainWindow::suggestedSavePath() const
{
    if (!m_document->filePath().isEmpty())
        return m_document->filePath();
    const QFileInfo imported(m_document->importedFrom());
    if (!m_document->importedFrom().isEmpty())
        return imported.dir().filePath(imported.completeBaseName() + QStringLiteral(".gltf"));
    const QString dir =
        QSettings()
            .value(QLatin1String(kDirectoryKey),
                   QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
            .toString();
    return QDir(dir).filePath(tr("Untitled") + QStringLiteral(".gltf"));
}

bool MainWindow::saveAs()
{
    if (!m_interactive)
        return false; // a file dialog would wait for an answer nobody gives
    const QString start = suggestedSavePath();
    QFileDialog dialog(this, tr("Save Scene As"), start);
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    const QString gltf = tr("glTF (*.gltf)"), glb = tr("Binary glTF (*.glb)");
    dialog.setNameFilters({gltf, glb});
    const bool isGlb = start.endsWith(QLatin1String(".glb"), Qt::CaseInsensitive);
    dialog.selectNameFilter(isGlb ? glb : gltf);
    dialog.setDefaultSuffix(isGlb ? QStringLiteral("glb") : QStringLiteral("gltf"));
    connect(&dialog, &QFileDialog::filterSelected, &dialog, [&dialog, glb](const QString& filter) {
        dialog.setDefaultSuffix(filter == glb ? QStringLiteral("glb") : QStringLiteral("gltf"));
    });
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return false;
    const QString path = dialog.selectedFiles().constFirst();
    QSettings().setValue(QLatin1String(kDirectoryKey), QFileInfo(path).absolutePath());
    return saveFile(path);
}

EditorState MainWindow::editorState()
{
    EditorState state;
    state.view = m_viewport->cameraController().camera();
    state.render = m_document->scene().editor.render; // edited through commands, never elsewhere
    state.animation = m_document->animation();
    return state;
}

bool MainWindow::saveFile(const QString& path)
{
    // The file carries the editor's state too (LUCENT_editor): the view, render settings, clip.
    m_document->setEditorState(editorState());
    const std::string error =
        GltfExporter::save(m_document->scene(), QFile::encodeName(path).toStdString());
    if (!error.empty()) {
        reportError(tr("Save Failed"),
                    tr("Could not save \"%1\":\n%2")
                        .arg(QDir::toNativeSeparators(path), QString::fromStdString(error)));
        return false;
    }
    m_document->setFilePath(QFileInfo(path).absoluteFilePath());
    m_document->markSaved();
    m_recent->add(path);
    updateTitle();
    statusBar()->showMessage(tr("Saved \"%1\".").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

// ---- crash recovery --------------------------------------------------------------------------

bool MainWindow::offerRecovery()
{
    if (!m_interactive)
        return false;
    const QStringList orphans = Autosave::orphanedSlots();
    if (orphans.isEmpty())
        return false;
    // One document per window: the newest is offered; older ones wait for the next start.
    const RecoverySlot slot = Autosave::readSlot(orphans.constFirst());
    // An unsaved import is named after the file it came from, as it was in the title bar.
    const QString named = slot.originalPath.isEmpty() ? slot.importedFrom : slot.originalPath;
    const QString name = named.isEmpty() ? tr("Untitled") : QFileInfo(named).fileName();
    QMessageBox box(QMessageBox::Question, tr("Restore Unsaved Changes"),
                    tr("Lucent closed unexpectedly. Restore the unsaved changes to \"%1\" from %2?")
                        .arg(name, QLocale().toString(slot.savedAt.toLocalTime(),
                                                      QLocale::ShortFormat)),
                    QMessageBox::NoButton, this);
    QPushButton* restore = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
    box.addButton(QMessageBox::Discard);
    box.setDefaultButton(restore);
    // No escape button: closing the box must not throw work away by accident.
    box.exec();
    if (box.clickedButton() == restore)
        return restoreRecovery(slot.scenePath);
    Autosave::removeSlot(slot.scenePath);
    return false;
}

bool MainWindow::restoreRecovery(const QString& slotPath)
{
    if (m_loading || !maybeSave())
        return false;
    const RecoverySlot slot = Autosave::readSlot(slotPath);
    m_loading = true;
    std::optional<ImportResult> result = SceneLoadTask::run(this, slotPath);
    m_loading = false;
    if (!result) {
        statusBar()->showMessage(tr("Restoring the unsaved changes was cancelled."), 5000);
        return false;
    }
    if (!result->ok) {
        // The slot stays: it may be the only copy of the work, and the next start asks again.
        reportError(tr("Restore Failed"),
                    tr("Could not restore the unsaved changes from \"%1\":\n%2")
                        .arg(QDir::toNativeSeparators(slotPath),
                             QString::fromStdString(result->error)));
        return false;
    }
    for (const std::string& warning : result->warnings)
        qWarning("%s: %s", qPrintable(slotPath), warning.c_str());
    // The scene differs from the file it names (or there is none yet): reset() makes the
    // document clean, markModified() makes Save and the close prompt see the difference.
    m_document->reset(std::move(result->scene), slot.originalPath, slot.originalPath.isEmpty() ? slot.importedFrom : QString());
    m_document->markModified();
    // Into this editor's slot before the orphan goes, so a second crash now still loses nothing.
    if (m_autosave->saveNow() && QFileInfo(slotPath) != QFileInfo(m_autosave->slotPath()))
        Autosave::removeSlot(slotPath);
    statusBar()->showMessage(
        tr("Restored the unsaved changes to \"%1\". Save to keep them.").arg(displayName()),
        10000);
    return true;
}

// ---- layout ----------------------------------------------------------------------------------

void MainWindow::resetLayout()
{
    // Re-adding a dock moves it: this is the layout a first start gets.
    for (QDockWidget* dock : {static_cast<QDockWidget*>(m_outliner),
                              static_cast<QDockWidget*>(m_inspector), m_undoDock}) {
        dock->setFloating(false);
        dock->show();
    }
    addDockWidget(Qt::LeftDockWidgetArea, m_outliner);
    addDockWidget(Qt::RightDockWidgetArea, m_inspector);
    addDockWidget(Qt::RightDockWidgetArea, m_undoDock);
    splitDockWidget(m_inspector, m_undoDock, Qt::Vertical);
    m_pathTraceDock->setFloating(false);
    addDockWidget(Qt::BottomDockWidgetArea, m_pathTraceDock);
    m_pathTraceDock->hide();
    m_bvhDock->setFloating(false);
    addDockWidget(Qt::BottomDockWidgetArea, m_bvhDock);
    m_bvhDock->hide();
    m_voxelGridDock->setFloating(false);
    addDockWidget(Qt::RightDockWidgetArea, m_voxelGridDock);
    m_voxelGridDock->hide();
    m_timelineDock->setFloating(false);
    addDockWidget(Qt::BottomDockWidgetArea, m_timelineDock);
    m_timelineDock->show();
    // A tab beside the timeline: the chart wants the bottom area's width.
    m_chartsDock->setFloating(false);
    addDockWidget(Qt::BottomDockWidgetArea, m_chartsDock);
    tabifyDockWidget(m_timelineDock, m_chartsDock);
    m_chartsDock->hide();
    m_timelineDock->raise();
    resizeDocks({m_outliner, m_inspector}, {260, 360}, Qt::Horizontal);
    resizeDocks({m_inspector, m_undoDock}, {480, 200}, Qt::Vertical);
}

void MainWindow::saveLayout() const
{
    QSettings settings;
    settings.setValue(QLatin1String(kGeometryKey), saveGeometry());
    settings.setValue(QLatin1String(kStateKey), saveState(kLayoutVersion));
}

bool MainWindow::restoreLayout()
{
    QSettings settings;
    const QByteArray geometry = settings.value(QLatin1String(kGeometryKey)).toByteArray();
    const QByteArray state = settings.value(QLatin1String(kStateKey)).toByteArray();
    if (!geometry.isEmpty())
        restoreGeometry(geometry);
    return !state.isEmpty() && restoreState(state, kLayoutVersion);
}

// ---- events ----------------------------------------------------------------------------------

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (m_loading || !m_videoExport->confirmClose() || !maybeSave()) {
        event->ignore();
        return;
    }
    m_videoExport->cancel(); // the exporter stops; nothing is left under the output's name
    saveLayout();
    // Saved or given up on purpose: nothing for the next start to offer.
    m_autosave->discard();
    event->accept();
}

QString MainWindow::sceneFileFromDrop(const QMimeData* mime)
{
    if (!mime || !mime->hasUrls())
        return {};
    for (const QUrl& url : mime->urls()) {
        const QString path = url.toLocalFile();
        if (!path.isEmpty() &&
            (isGltfPath(path) || AssimpImporter::canRead(QFile::encodeName(path).toStdString())))
            return path;
    }
    return {};
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (!sceneFileFromDrop(event->mimeData()).isEmpty())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QString path = sceneFileFromDrop(event->mimeData());
    if (path.isEmpty())
        return;
    event->acceptProposedAction();
    // Open after the drop has finished: the load runs an event loop of its own, and the drag
    // source is still waiting for this drop to complete.
    QTimer::singleShot(0, this, [this, path] { openFile(path); });
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    switch (event->type()) {
    case QEvent::DragEnter:
    case QEvent::DragMove: {
        auto* drag = static_cast<QDragMoveEvent*>(event);
        if (sceneFileFromDrop(drag->mimeData()).isEmpty())
            break;
        drag->acceptProposedAction();
        return true;
    }
    case QEvent::Drop: {
        auto* drop = static_cast<QDropEvent*>(event);
        if (sceneFileFromDrop(drop->mimeData()).isEmpty())
            break;
        dropEvent(drop);
        return true;
    }
    default:
        break;
    }
    return QMainWindow::eventFilter(watched, event);
}

} // namespace lucent
