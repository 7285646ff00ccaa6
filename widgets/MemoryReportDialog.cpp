#include "MemoryReportDialog.h"

#include "Viewport.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace lucent {

namespace {
QString mib(std::size_t bytes) { return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 2); }

QTableWidgetItem* cell(const QString& text, bool number)
{
    auto* item = new QTableWidgetItem(text);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    if (number)
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}
} // namespace

MemoryReportDialog::MemoryReportDialog(Viewport* viewport, QWidget* parent)
    : QDialog(parent), m_viewport(viewport), m_table(new QTableWidget(MemoryReport::kCount + 1, 3, this)),
      m_summary(new QLabel(this))
{
    setObjectName(QStringLiteral("memoryReportDialog"));
    setWindowTitle(tr("Memory Report"));
    m_table->setObjectName(QStringLiteral("memoryTable"));
    m_table->setHorizontalHeaderLabels({tr("Subsystem"), tr("CPU MiB"), tr("GPU MiB")});
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_summary->setWordWrap(true);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    QPushButton* refreshButton = buttons->addButton(tr("&Refresh"), QDialogButtonBox::ActionRole);
    refreshButton->setObjectName(QStringLiteral("refreshMemory"));
    // A repaint first: changes not drawn yet (the viewport uploads lazily) reach the renderer,
    // and the frame's signal refreshes the table again.
    connect(refreshButton, &QPushButton::clicked, this, [this] {
        m_viewport->update();
        refresh();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_viewport, &Viewport::frameRendered, this, [this] {
        if (isVisible())
            refresh();
    });

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("What the viewport's renderer holds for the open document, summed from its "
                                    "buffers, textures and arrays as allocated."),
                                 this));
    layout->addWidget(m_table);
    layout->addWidget(m_summary);
    layout->addWidget(buttons);
    resize(440, 400);
    refresh();
}

QString MemoryReportDialog::subsystemName(MemorySubsystem s)
{
    switch (s) {
    case MemorySubsystem::Geometry: return tr("Geometry");
    case MemorySubsystem::Bvh: return tr("BVH");
    case MemorySubsystem::Textures: return tr("Textures");
    case MemorySubsystem::VoxelGrid: return tr("Voxel grid");
    case MemorySubsystem::RenderTargets: return tr("G-buffer and targets");
    case MemorySubsystem::Shadows: return tr("Shadow maps");
    case MemorySubsystem::PathTrace: return tr("Path tracing");
    case MemorySubsystem::Other:
    case MemorySubsystem::Count: break;
    }
    return tr("Other");
}

void MemoryReportDialog::refresh()
{
    m_report = m_viewport->memoryReport();
    int row = 0;
    for (const MemoryUse& u : m_report.rows) {
        m_table->setItem(row, 0, cell(subsystemName(u.subsystem), false));
        m_table->setItem(row, 1, cell(mib(u.cpuBytes), true));
        m_table->setItem(row, 2, cell(mib(u.gpuBytes), true));
        ++row;
    }
    m_table->setItem(row, 0, cell(tr("Total"), false));
    m_table->setItem(row, 1, cell(mib(m_report.cpuTotal()), true));
    m_table->setItem(row, 2, cell(mib(m_report.gpuTotal()), true));
    const std::size_t triangles = m_viewport->renderScene().triangleCount();
    const MemoryUse& g = m_report[MemorySubsystem::Geometry];
    const MemoryUse& b = m_report[MemorySubsystem::Bvh];
    const std::size_t perTriangle = g.cpuBytes + g.gpuBytes + b.cpuBytes + b.gpuBytes;
    m_summary->setText(triangles ? tr("%1 triangles: %2 bytes of geometry and BVH per triangle (CPU and GPU).")
                                       .arg(triangles)
                                       .arg(double(perTriangle) / double(triangles), 0, 'f', 1)
                                 : tr("No triangles."));
}

} // namespace lucent
