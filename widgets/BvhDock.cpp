#include "BvhDock.h"

#include "Viewport.h" // first: it brings glad before any Qt GL header

#include "HeatLegend.h"
#include "PathTraceDisplay.h"
#include "PathTraceImageView.h"
#include "document/Document.h"
#include "document/RenderSceneBuilder.h"

#include <QCheckBox>
#include <QColor>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMetaObject>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

const QString kOverlayOwner = QStringLiteral("bvh");

/// The heat image's view, asking for about the heat image's own size (the path-trace dock's
/// asks for much more), so that the dock opens low and leaves the viewport its height.
class HeatView : public PathTraceImageView
{
public:
    using PathTraceImageView::PathTraceImageView;
    QSize sizeHint() const override { return {BvhDock::kHeatWidth, BvhDock::kHeatWidth * 9 / 16}; }
};

/// A table cell holding a number (so the column sorts by value), shown to `decimals` places.
QTableWidgetItem* numberItem(double value, int decimals = 0)
{
    auto* item = new QTableWidgetItem;
    const double scale = std::pow(10.0, decimals);
    item->setData(Qt::DisplayRole, decimals == 0 ? QVariant(qlonglong(value)) : QVariant(std::round(value * scale) / scale));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

void setRow(QTableWidget* table, int row, const BvhTreeRow& tree, bool tlas)
{
    auto* name = new QTableWidgetItem(tree.name);
    name->setData(Qt::UserRole, tlas ? -1 : int(tree.mesh));
    if (tlas) {
        QFont bold = name->font();
        bold.setBold(true);
        name->setFont(bold);
    }
    table->setItem(row, BvhDock::ColumnName, name);
    table->setItem(row, BvhDock::ColumnInstances, numberItem(double(tree.instances)));
    table->setItem(row, BvhDock::ColumnTriangles, tlas ? new QTableWidgetItem : numberItem(double(tree.stats.triangles)));
    table->setItem(row, BvhDock::ColumnNodes, numberItem(double(tree.stats.nodes)));
    table->setItem(row, BvhDock::ColumnLeaves, numberItem(double(tree.stats.leaves)));
    table->setItem(row, BvhDock::ColumnDepth, numberItem(double(tree.stats.maxDepth)));
    table->setItem(row, BvhDock::ColumnSah, numberItem(tree.stats.sah, 2));
    table->setItem(row, BvhDock::ColumnBuildMs, numberItem(tree.buildMilliseconds, 2));
}

} // namespace

BvhDock::BvhDock(Viewport* viewport, Document* document, QWidget* parent)
    : QDockWidget(tr("BVH"), parent), m_viewport(viewport), m_document(document)
{
    setObjectName(QStringLiteral("bvhDock"));
    m_pool.setMaxThreadCount(1);
    auto* body = new QWidget(this);
    auto* columns = new QHBoxLayout(body);
    columns->setContentsMargins(4, 4, 4, 4);

    auto* left = new QVBoxLayout;
    m_status = new QLabel(body);
    m_status->setObjectName(QStringLiteral("bvhStatus"));
    m_status->setWordWrap(true);
    left->addWidget(m_status);
    m_table = new QTableWidget(0, ColumnCount, body);
    m_table->setObjectName(QStringLiteral("bvhTable"));
    m_table->setHorizontalHeaderLabels({tr("Mesh"), tr("Inst."), tr("Triangles"), tr("Nodes"), tr("Leaves"),
                                        tr("Depth"), tr("SAH"), tr("Build ms")});
    m_table->horizontalHeaderItem(ColumnInstances)->setToolTip(tr("Instances drawing the mesh"));
    m_table->horizontalHeaderItem(ColumnDepth)->setToolTip(tr("Edges from the root to the deepest leaf"));
    m_table->horizontalHeaderItem(ColumnSah)
        ->setToolTip(tr("Expected cost of a ray that hits the root box: 1 per interior node visited, 1 per "
                        "triangle tested, weighted by surface area"));
    m_table->horizontalHeaderItem(ColumnBuildMs)->setToolTip(tr("The tree's last full build, in milliseconds"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->setWordWrap(false);
    // Every column as wide as its figures (names first), scrolling sideways in a narrow dock.
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setSortingEnabled(true);
    left->addWidget(m_table, 1);
    columns->addLayout(left, 3);

    auto* right = new QVBoxLayout;
    auto* boxGroup = new QGroupBox(tr("Node boxes"), body);
    auto* boxForm = new QFormLayout(boxGroup);
    m_showBoxes = new QCheckBox(tr("Draw in the viewport"), boxGroup);
    m_showBoxes->setObjectName(QStringLiteral("bvhShowBoxes"));
    m_showBoxes->setChecked(true);
    boxForm->addRow(m_showBoxes);
    auto* depthRow = new QHBoxLayout;
    m_minDepth = new QSpinBox(boxGroup);
    m_minDepth->setObjectName(QStringLiteral("bvhMinDepth"));
    m_maxDepth = new QSpinBox(boxGroup);
    m_maxDepth->setObjectName(QStringLiteral("bvhMaxDepth"));
    for (QSpinBox* s : {m_minDepth, m_maxDepth})
        s->setRange(0, int(Bvh::maxDepth));
    m_maxDepth->setValue(3);
    depthRow->addWidget(m_minDepth);
    depthRow->addWidget(new QLabel(tr("to"), boxGroup));
    depthRow->addWidget(m_maxDepth);
    depthRow->addStretch(1);
    boxForm->addRow(tr("Depth:"), depthRow);
    m_scope = new QComboBox(boxGroup);
    m_scope->setObjectName(QStringLiteral("bvhScope"));
    m_scope->addItems({tr("All meshes"), tr("Selected node's mesh"), tr("Top level (instances)")});
    boxForm->addRow(tr("Trees:"), m_scope);
    m_depthKey = new QLabel(boxGroup);
    m_depthKey->setObjectName(QStringLiteral("bvhDepthKey"));
    m_depthKey->setToolTip(tr("The colour of each depth"));
    boxForm->addRow(tr("Colours:"), m_depthKey);
    m_boxStatus = new QLabel(boxGroup);
    m_boxStatus->setObjectName(QStringLiteral("bvhBoxStatus"));
    m_boxStatus->setWordWrap(true);
    boxForm->addRow(m_boxStatus);
    right->addWidget(boxGroup);
    right->addStretch(1);
    columns->addLayout(right, 0);

    auto* heatGroup = new QGroupBox(tr("Traversal heat"), body);
    heatGroup->setToolTip(tr("BVH nodes each camera ray of the viewport's view enters (TLAS and BLAS)"));
    auto* heatLayout = new QVBoxLayout(heatGroup);
    m_heatView = new HeatView(heatGroup);
    m_heatView->setObjectName(QStringLiteral("bvhHeatView"));
    m_heatView->setMinimumSize(128, 72);
    heatLayout->addWidget(m_heatView, 1);
    auto* heatRow = new QHBoxLayout;
    m_heatButton = new QPushButton(tr("Update"), heatGroup);
    m_heatButton->setObjectName(QStringLiteral("bvhHeatUpdate"));
    m_heatButton->setToolTip(tr("Trace the viewport's view again and count the BVH nodes each camera ray enters"));
    heatRow->addWidget(m_heatButton);
    m_legend = new HeatLegend(heatGroup);
    m_legend->setObjectName(QStringLiteral("bvhHeatLegend"));
    heatRow->addWidget(m_legend);
    heatRow->addStretch(1);
    heatLayout->addLayout(heatRow);
    m_heatStatus = new QLabel(heatGroup);
    m_heatStatus->setObjectName(QStringLiteral("bvhHeatStatus"));
    m_heatStatus->setWordWrap(true);
    heatLayout->addWidget(m_heatStatus);
    columns->addWidget(heatGroup, 2);
    setWidget(body);
    m_legend->hide();
    m_heatView->setMessage(tr("No heat image yet"));

    m_buildTimer.setSingleShot(true);
    m_buildTimer.setInterval(150); // a drag or an animation rebuilds once it rests, not per frame
    connect(&m_buildTimer, &QTimer::timeout, this, &BvhDock::startBuild);
    m_cameraTimer.setInterval(200);
    connect(&m_cameraTimer, &QTimer::timeout, this, &BvhDock::pollCamera);

    connect(m_showBoxes, &QCheckBox::toggled, this, &BvhDock::refreshBoxes);
    connect(m_minDepth, &QSpinBox::valueChanged, this, [this](int v) {
        if (m_maxDepth->value() < v)
            m_maxDepth->setValue(v); // refreshes through its own signal
        refreshBoxes();
    });
    connect(m_maxDepth, &QSpinBox::valueChanged, this, [this](int v) {
        if (m_minDepth->value() > v)
            m_minDepth->setValue(v);
        refreshBoxes();
    });
    connect(m_scope, &QComboBox::currentIndexChanged, this, &BvhDock::refreshBoxes);
    connect(m_heatButton, &QPushButton::clicked, this, &BvhDock::updateHeat);
    connect(document, &Document::changed, this, [this](ChangeFlags what) {
        if (RenderSceneBuilder::renderChanges(what) & (RenderChangeGeometry | RenderChangeInstances))
            scheduleBuild();
    });
    connect(document, &Document::sceneReset, this, [this] {
        // The old scene's trees say nothing about the new one: gone at once, not when the build is back.
        m_inspection.reset();
        m_table->setRowCount(0);
        clearBoxes();
        scheduleBuild();
    });
    connect(document, &Document::selectionChanged, this, [this] {
        if (BvhBoxScope(m_scope->currentIndex()) == BvhBoxScope::SelectedNode)
            refreshBoxes();
    });
    m_status->setText(statusText());
}

BvhDock::~BvhDock()
{
    m_pool.clear();
    m_pool.waitForDone();
}

// ---- the trees -------------------------------------------------------------------------------

std::vector<QString> BvhDock::meshNames() const
{
    const Scene& scene = m_document->scene();
    const RenderScene& rs = m_viewport->renderScene();
    auto nameOf = [&](int mesh) {
        const std::string& name = mesh >= 0 && mesh < int(scene.meshes.size()) ? scene.meshes[mesh].name : std::string();
        return name.empty() ? tr("Mesh %1").arg(mesh) : QString::fromStdString(name);
    };
    std::vector<QString> names(rs.meshes.size());
    for (std::size_t m = 0; m < names.size() && m < scene.meshes.size(); ++m)
        names[m] = nameOf(int(m));
    // Skinned and morphed nodes trace their own deformed copy of the mesh.
    for (const auto& [id, mesh] : rs.nodeMeshes)
        if (const Node* node = scene.node(id); node && mesh < names.size())
            names[mesh] = tr("%1 (deformed by %2)").arg(nameOf(node->mesh), QString::fromStdString(node->name));
    return names;
}

void BvhDock::scheduleBuild()
{
    m_stale = true;
    if (isVisible())
        m_buildTimer.start();
}

void BvhDock::startBuild()
{
    m_buildTimer.stop();
    m_stale = false;
    m_building = true;
    m_status->setText(statusText());
    const std::uint64_t generation = ++m_buildWanted;
    // The scene as the viewport draws it (posed); the worker gets its own copy.
    auto scene = std::make_shared<RenderScene>(m_viewport->renderScene());
    auto names = std::make_shared<std::vector<QString>>(meshNames());
    m_pool.start([this, generation, scene, names] {
        if (generation != m_buildWanted.load())
            return; // a newer build is queued behind this one
        std::shared_ptr<const BvhInspection> inspection;
        QString error;
        try {
            inspection = std::make_shared<const BvhInspection>(std::move(*scene), std::move(*names));
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        QMetaObject::invokeMethod(
            this, [this, generation, inspection, error] { onBuilt(generation, inspection, error); },
            Qt::QueuedConnection);
    });
}

void BvhDock::onBuilt(std::uint64_t generation, std::shared_ptr<const BvhInspection> inspection, const QString& error)
{
    if (generation != m_buildWanted.load())
        return; // the scene changed again meanwhile: the newer build's answer is the one to show
    m_building = false;
    m_buildError = error;
    m_inspection = std::move(inspection);
    fillTable();
    m_status->setText(statusText());
    refreshBoxes();
    if (isVisible())
        updateHeat();
    emit built();
}

void BvhDock::fillTable()
{
    m_table->setSortingEnabled(false); // rows filled while sorting is on would move under us
    m_table->setRowCount(0);
    if (m_inspection) {
        const auto& rows = m_inspection->blasRows();
        m_table->setRowCount(int(rows.size()) + 1);
        BvhTreeRow tlas = m_inspection->tlasRow();
        tlas.name = tr("TLAS (top level)");
        setRow(m_table, 0, tlas, true);
        for (std::size_t i = 0; i < rows.size(); ++i)
            setRow(m_table, int(i) + 1, rows[i], false);
    }
    m_table->setSortingEnabled(true);
    if (!m_sortChosen) { // the largest meshes first, until the user sorts otherwise
        m_sortChosen = true;
        m_table->sortByColumn(ColumnTriangles, Qt::DescendingOrder);
    }
}

QString BvhDock::statusText() const
{
    if (m_building)
        return tr("Building…");
    if (!m_buildError.isEmpty())
        return tr("The BVH could not be built: %1").arg(m_buildError);
    if (!m_inspection)
        return m_stale ? tr("Not built yet") : QString();
    std::size_t triangles = 0;
    for (const BvhTreeRow& row : m_inspection->blasRows())
        triangles += row.stats.triangles;
    const QLocale locale;
    return tr("%1 BLAS (%2 triangles) and a TLAS over %3 instances, built with statistics in %4 ms")
        .arg(locale.toString(qlonglong(m_inspection->blasRows().size())), locale.toString(qlonglong(triangles)),
             locale.toString(qlonglong(m_inspection->tlasRow().instances)),
             locale.toString(m_inspection->totalMilliseconds(), 'f', 0));
}

// ---- node boxes ------------------------------------------------------------------------------

void BvhDock::setBoxesShown(bool on) { m_showBoxes->setChecked(on); }

void BvhDock::setDepthRange(int minDepth, int maxDepth)
{
    const QSignalBlocker blockMin(m_minDepth), blockMax(m_maxDepth);
    m_minDepth->setValue(minDepth);
    m_maxDepth->setValue(std::max(minDepth, maxDepth));
    refreshBoxes();
}

void BvhDock::setBoxScope(BvhBoxScope scope) { m_scope->setCurrentIndex(int(scope)); }

void BvhDock::refreshBoxes()
{
    if (!isVisible() || !m_showBoxes->isChecked() || !m_inspection) {
        clearBoxes();
        return;
    }
    m_boxes = BvhBoxOverlay::make(*m_inspection, BvhBoxScope(m_scope->currentIndex()), m_document->selectedNode(),
                                  m_minDepth->value(), m_maxDepth->value(), kBoxCap);
    m_viewport->setOverlayLines(kOverlayOwner, m_boxes.lines);
    m_boxesSent = !m_boxes.lines.empty();
    m_boxStatus->setText(boxStatusText());
    updateDepthKey();
}

void BvhDock::updateDepthKey()
{
    // One swatch per depth of the range (the first dozen): which colour is which level.
    QString key;
    const int last = std::min(m_maxDepth->value(), m_minDepth->value() + 11);
    for (int d = m_minDepth->value(); d <= last; ++d) {
        const glm::vec4 c = BvhBoxOverlay::depthColour(d);
        key += QStringLiteral("<span style=\"color:%1\">&#9632;</span>%2 ")
                   .arg(QColor::fromRgbF(c.r, c.g, c.b).name())
                   .arg(d);
    }
    if (last < m_maxDepth->value())
        key += QStringLiteral("…");
    m_depthKey->setText(key);
}

void BvhDock::clearBoxes()
{
    m_boxes = {};
    if (m_boxesSent)
        m_viewport->setOverlayLines(kOverlayOwner, {});
    m_boxesSent = false;
    m_boxStatus->setText(boxStatusText());
}

QString BvhDock::boxStatusText() const
{
    if (!m_showBoxes->isChecked())
        return tr("Not drawn");
    if (!m_inspection)
        return QString();
    const BvhBoxScope scope = BvhBoxScope(m_scope->currentIndex());
    if (scope == BvhBoxScope::SelectedNode && m_boxes.inRange == 0) {
        const Node* node = m_document->scene().node(m_document->selectedNode());
        if (!node)
            return tr("Select a node to see its mesh's boxes");
        if (node->mesh < 0)
            return tr("\"%1\" has no mesh").arg(QString::fromStdString(node->name));
    }
    const QLocale locale;
    if (m_boxes.drawn < m_boxes.inRange)
        return tr("%1 of %2 boxes drawn (the shallowest; at most %3)")
            .arg(locale.toString(qlonglong(m_boxes.drawn)), locale.toString(qlonglong(m_boxes.inRange)),
                 locale.toString(qlonglong(kBoxCap)));
    return tr("Boxes drawn: %1").arg(locale.toString(qlonglong(m_boxes.drawn)));
}

// ---- traversal heat --------------------------------------------------------------------------

QSize BvhDock::heatSize() const
{
    const QSize view = m_viewport->size();
    const double aspect = view.width() > 0 && view.height() > 0 ? double(view.height()) / view.width() : 0.75;
    return {kHeatWidth, std::max(1, int(std::lround(kHeatWidth * aspect)))};
}

void BvhDock::updateHeat()
{
    const std::shared_ptr<const BvhInspection> inspection = m_inspection;
    if (!inspection)
        return; // the build's answer asks for one
    const RenderCamera camera = m_viewport->cameraController().camera();
    const QSize size = heatSize();
    m_heatCamera = camera;
    m_heatSize = size;
    m_heatBusy = true;
    m_heatStatus->setText(heatStatusText());
    const std::uint64_t generation = ++m_heatWanted;
    m_pool.start([this, generation, inspection, camera, size] {
        if (generation != m_heatWanted.load())
            return; // the camera moved on already
        std::vector<float> heat = inspection->traversalHeat(camera, size.width(), size.height());
        QMetaObject::invokeMethod(
            this,
            [this, generation, size, heat = std::move(heat)]() mutable {
                onHeat(generation, size.width(), size.height(), std::move(heat));
            },
            Qt::QueuedConnection);
    });
}

void BvhDock::onHeat(std::uint64_t generation, int width, int height, std::vector<float> heat)
{
    if (generation != m_heatWanted.load())
        return;
    m_heatBusy = false;
    m_heat = std::move(heat);
    m_heatImage = pathTraceDisplayImage(m_heat, width, height, PathTraceLayer::Heat);
    m_heatView->setImage(m_heatImage);
    m_heatView->setMessage(QString());
    m_legend->setScale(pathTraceHeatScale(m_heat));
    m_legend->show();
    m_heatStatus->setText(heatStatusText());
    emit heatUpdated();
}

QString BvhDock::heatStatusText() const
{
    if (m_heatBusy)
        return tr("Tracing…");
    if (m_heat.size() < 2)
        return QString();
    float lo = m_heat[0], hi = m_heat[0];
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < m_heat.size(); i += 2) {
        lo = std::min(lo, m_heat[i]);
        hi = std::max(hi, m_heat[i]);
        sum += m_heat[i];
    }
    return tr("Nodes per camera ray: min %1, mean %2, max %3")
        .arg(double(lo), 0, 'f', 0)
        .arg(sum / double(m_heat.size() / 2), 0, 'f', 1)
        .arg(double(hi), 0, 'f', 0);
}

void BvhDock::pollCamera()
{
    if (!m_inspection || !m_heatCamera)
        return;
    if (m_viewport->cameraController().camera() != *m_heatCamera || heatSize() != m_heatSize)
        updateHeat();
}

// ---- visibility ------------------------------------------------------------------------------

void BvhDock::showEvent(QShowEvent* event)
{
    QDockWidget::showEvent(event);
    m_cameraTimer.start();
    if (m_stale || (!m_inspection && !m_building))
        startBuild();
    else
        refreshBoxes();
}

void BvhDock::hideEvent(QHideEvent* event)
{
    QDockWidget::hideEvent(event);
    m_cameraTimer.stop();
    m_buildTimer.stop();
    clearBoxes(); // nobody looks at the dock: its boxes would only clutter the view
}

} // namespace lucent
