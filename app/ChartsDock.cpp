#include "ChartsDock.h"

#include "QualityBenchJob.h"
#include "Viewport.h"
#include "document/Document.h"
#include "quality/QualityJson.h"

#include <QComboBox>
#include <QDateTime>
#include <QFileDialog>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace lucent {

namespace {
struct SizeChoice
{
    int width, height;
};
// 16:9 like the viewport mostly is; the smallest is a look in seconds even on software GL.
constexpr SizeChoice kSizes[] = {{64, 36}, {160, 90}, {320, 180}, {640, 360}};
/// 160 x 90 with a 256 spp reference: the first measurement takes seconds on a software GL
/// (the reference, the longest step, on the CPU path tracer there: lucent bench quality's
/// --reference-backend auto); 320 x 180 at 1024 spp took over 16 minutes on llvmpipe.
constexpr int kDefaultSize = 1;
constexpr int kDefaultReferenceSpp = 256;
const QLatin1String kModeKey("charts/quick"), kSizeKey("charts/size"), kReferenceKey("charts/referenceSpp"),
    kMetricKey("charts/metric");
} // namespace

ChartsDock::ChartsDock(Viewport* viewport, Document* document, QWidget* parent)
    : QDockWidget(tr("Charts"), parent), m_viewport(viewport), m_document(document),
      m_job(new QualityBenchJob(this))
{
    setObjectName(QStringLiteral("chartsDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);

    auto* controls = new QHBoxLayout;
    m_measure = new QPushButton(tr("Measure"), body);
    m_measure->setObjectName(QStringLiteral("chartsMeasure"));
    m_measure->setToolTip(tr("Measure every method's error against a converged path-traced reference and its "
                             "render time, for this scene through the viewport's view"));
    m_cancel = new QPushButton(tr("Cancel"), body);
    m_cancel->setObjectName(QStringLiteral("chartsCancel"));
    m_mode = new QComboBox(body);
    m_mode->setObjectName(QStringLiteral("chartsMode"));
    m_mode->addItem(tr("Quick"), true);
    m_mode->addItem(tr("Full"), false);
    m_mode->setToolTip(tr("Quick: one VXGI grid and 1 and 4 samples per pixel. Full: grids 64 to 384 and "
                          "1 to 256 samples per pixel"));
    m_size = new QComboBox(body);
    m_size->setObjectName(QStringLiteral("chartsSize"));
    for (const SizeChoice& s : kSizes)
        m_size->addItem(QStringLiteral("%1 × %2").arg(s.width).arg(s.height), QSize(s.width, s.height));
    m_size->setCurrentIndex(kDefaultSize);
    m_size->setToolTip(tr("The size of every image measured"));
    m_referenceSpp = new QSpinBox(body);
    m_referenceSpp->setObjectName(QStringLiteral("chartsReferenceSpp"));
    m_referenceSpp->setRange(16, 65536);
    m_referenceSpp->setValue(kDefaultReferenceSpp);
    m_referenceSpp->setSuffix(tr(" spp reference"));
    m_referenceSpp->setToolTip(tr("Samples per pixel of the path-traced reference (cached: a second measurement "
                                  "of the same scene and view reuses it)"));
    m_metric = new QComboBox(body);
    m_metric->setObjectName(QStringLiteral("chartsMetric"));
    for (const char* name : {"relmse", "rmse", "flip", "ssim"})
        m_metric->addItem(QualityChart::metricTitle(*QualityChart::metricFromName(name)), QString::fromLatin1(name));
    m_saveJson = new QPushButton(tr("Save Records..."), body);
    m_saveJson->setObjectName(QStringLiteral("chartsSaveJson"));
    m_savePng = new QPushButton(tr("Save Chart..."), body);
    m_savePng->setObjectName(QStringLiteral("chartsSavePng"));
    controls->addWidget(m_measure);
    controls->addWidget(m_cancel);
    controls->addWidget(m_mode);
    controls->addWidget(m_size);
    controls->addWidget(m_referenceSpp);
    controls->addSpacing(12);
    controls->addWidget(new QLabel(tr("Error:"), body));
    controls->addWidget(m_metric);
    controls->addStretch(1);
    controls->addWidget(m_saveJson);
    controls->addWidget(m_savePng);
    layout->addLayout(controls);

    auto* statusRow = new QHBoxLayout;
    m_progress = new QProgressBar(body);
    m_progress->setMaximumWidth(160);
    m_progress->setTextVisible(false);
    m_progress->hide();
    m_status = new QLabel(body);
    m_status->setObjectName(QStringLiteral("chartsStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    statusRow->addWidget(m_progress);
    statusRow->addWidget(m_status, 1);
    layout->addLayout(statusRow);

    auto* split = new QSplitter(Qt::Horizontal, body);
    auto* chartHolder = new QWidget(split);
    m_chartLayout = new QVBoxLayout(chartHolder);
    m_chartLayout->setContentsMargins(0, 0, 0, 0);
    m_table = new QTableWidget(0, ColumnCount, split);
    m_table->setObjectName(QStringLiteral("chartsTable"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    split->addWidget(chartHolder);
    split->addWidget(m_table);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);
    setWidget(body);

    connect(m_measure, &QPushButton::clicked, this, &ChartsDock::measure);
    connect(m_cancel, &QPushButton::clicked, this, &ChartsDock::cancel);
    // The choices are remembered for the next start, as the other docks remember theirs.
    const QSettings settings;
    m_mode->setCurrentIndex(std::max(0, m_mode->findData(settings.value(kModeKey, true).toBool())));
    const int size = m_size->findData(settings.value(kSizeKey).toSize());
    m_size->setCurrentIndex(size >= 0 ? size : kDefaultSize);
    m_referenceSpp->setValue(settings.value(kReferenceKey, kDefaultReferenceSpp).toInt());
    m_metric->setCurrentIndex(std::max(0, m_metric->findData(settings.value(kMetricKey, QStringLiteral("relmse")))));
    connect(m_mode, &QComboBox::currentIndexChanged, this,
            [this] { QSettings().setValue(kModeKey, m_mode->currentData()); });
    connect(m_size, &QComboBox::currentIndexChanged, this,
            [this] { QSettings().setValue(kSizeKey, m_size->currentData()); });
    connect(m_referenceSpp, &QSpinBox::valueChanged, this, [](int spp) { QSettings().setValue(kReferenceKey, spp); });
    connect(m_metric, &QComboBox::currentIndexChanged, this, [this] {
        QSettings().setValue(kMetricKey, m_metric->currentData());
        showRecords();
    });
    connect(m_job, &QualityBenchJob::progress, this, &ChartsDock::onProgress);
    connect(m_job, &QualityBenchJob::finished, this, &ChartsDock::onFinished);
    connect(m_saveJson, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Records"), QStringLiteral("quality.json"),
                                                          tr("JSON records (*.json)"));
        if (path.isEmpty())
            return;
        if (const QString error = saveRecords(path); !error.isEmpty())
            QMessageBox::warning(this, tr("Save Records"), error);
    });
    connect(m_savePng, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Chart"), QStringLiteral("quality.png"),
                                                          tr("PNG images (*.png)"));
        if (path.isEmpty())
            return;
        if (const QString error = saveChart(path); !error.isEmpty())
            QMessageBox::warning(this, tr("Save Chart"), error);
    });
    // Anything that changes what the renderers see makes the shown results stale; a rename or
    // a new animation time does not (the bench renders the scene at rest).
    connect(m_document, &Document::changed, this, [this](ChangeFlags what) {
        if (what & ~(ChangeNames | ChangePose))
            onSceneEdited();
    });
    connect(m_document, &Document::sceneReset, this, &ChartsDock::onSceneEdited);
    // The results are for one view: after the view moves they are marked, like an edit. Checked
    // after each frame, which is when a moved view shows.
    connect(m_viewport, &Viewport::frameRendered, this, [this] {
        if (m_records.empty() || m_viewMoved || m_job->isRunning())
            return;
        if (m_viewport->cameraController().camera() != m_measuredView) {
            m_viewMoved = true;
            setStatus(summary());
        }
    });
    // Shown from the View menu while tabbed behind another dock: bring it to the front.
    connect(toggleViewAction(), &QAction::triggered, this, [this](bool on) {
        if (on)
            raise();
    });

    showRecords();
    setStatus(tr("Measure runs every method on this scene through the viewport's view and charts its error "
                 "against its render time."));
    updateButtons();
}

QualityMetric ChartsDock::metric() const
{
    return QualityChart::metricFromName(m_metric->currentData().toString().toStdString())
        .value_or(QualityMetric::RelMse);
}

QString ChartsDock::statusText() const { return m_status->text(); }

void ChartsDock::setStatus(const QString& text) { m_status->setText(text); }

void ChartsDock::measure()
{
    if (m_job->isRunning())
        return;
    QualityBenchOptions o;
    o.quick = m_mode->currentData().toBool();
    const QSize size = m_size->currentData().toSize();
    o.width = size.width();
    o.height = size.height();
    o.referenceSpp = m_referenceSpp->value();
    o.cacheDir = m_cacheDir;
    o.viewCamera = m_viewport->cameraController().camera();
    m_runningView = *o.viewCamera;
    const QString path = m_document->filePath().isEmpty() ? m_document->importedFrom() : m_document->filePath();
    o.sceneName = path.isEmpty() ? QStringLiteral("untitled") : QFileInfo(path).fileName();
    m_runningWhat = tr("%1, %2 × %3, %4 spp reference, through the viewport's view")
                        .arg(o.quick ? tr("quick") : tr("full"))
                        .arg(o.width)
                        .arg(o.height)
                        .arg(o.referenceSpp);
    m_editedWhileMeasuring = false;
    m_startedMs = QDateTime::currentMSecsSinceEpoch();
    m_job->start(m_document->scene(), o);
    m_progress->setRange(0, 0);
    m_progress->show();
    setStatus(tr("Writing the scene for the bench..."));
    updateButtons();
}

void ChartsDock::cancel()
{
    if (m_job->isRunning()) {
        setStatus(tr("Cancelling..."));
        m_job->cancel();
    }
}

void ChartsDock::onProgress(int done, int total, const QString& label)
{
    if (total <= 0)
        return;
    // The reference is one long step without rows of its own: a busy bar while it renders.
    const bool reference = label.startsWith(QLatin1String("reference "));
    m_progress->setRange(0, reference ? 0 : total);
    m_progress->setValue(done);
    if (reference)
        setStatus(label.endsWith(QLatin1String("cached"))
                      ? tr("Reading the cached reference...")
                      : tr("Rendering the reference (%1 samples per pixel): the longest step...")
                            .arg(m_job->options().referenceSpp));
    else
        setStatus(tr("Measuring: row %1 of %2 done (%3)").arg(done).arg(total).arg(label));
}

void ChartsDock::onFinished(bool ok, const QString& message)
{
    m_progress->hide();
    const double seconds = double(QDateTime::currentMSecsSinceEpoch() - m_startedMs) / 1000.0;
    if (ok) {
        m_records = m_job->records();
        m_measuredWhat = m_runningWhat;
        m_measuredSeconds = seconds;
        m_stale = m_editedWhileMeasuring;
        m_measuredView = m_runningView;
        m_viewMoved = false;
        showRecords();
        setStatus(summary());
    } else if (m_job->outcome() == QualityBenchJob::Outcome::Cancelled) {
        setStatus(m_records.empty() ? message : message + QLatin1Char(' ') + tr("Shown: the previous measurement."));
    } else {
        setStatus(tr("The measurement failed: %1").arg(message));
    }
    updateButtons();
    emit measurementFinished(ok);
}

void ChartsDock::onSceneEdited()
{
    if (m_job->isRunning())
        m_editedWhileMeasuring = true;
    if (m_records.empty() || m_stale)
        return;
    m_stale = true;
    if (!m_job->isRunning())
        setStatus(summary());
}

QString ChartsDock::summary() const
{
    const int rows = int(m_records.size());
    const QString seconds = QString::number(m_measuredSeconds, 'f', 1);
    QString text = rows == 1 ? tr("Measured 1 row (%1) in %2 s.").arg(m_measuredWhat, seconds)
                             : tr("Measured %1 rows (%2) in %3 s.").arg(QString::number(rows), m_measuredWhat, seconds);
    if (m_stale)
        text += QLatin1Char(' ') + tr("Stale: the scene changed since this was measured.");
    else if (m_viewMoved)
        text += QLatin1Char(' ') + tr("Stale: the view moved since this was measured.");
    return text;
}

void ChartsDock::showRecords()
{
    QualityChartOptions options;
    options.metric = metric();
    QStringList warnings;
    QWidget* view = QualityChart::createView(m_records, options, nullptr, &warnings);
    view->setObjectName(QStringLiteral("chartsView"));
    view->setMinimumSize(320, 260); // below that the axis titles are cut short
    if (m_chartView) {
        m_chartLayout->replaceWidget(m_chartView, view);
        delete m_chartView;
    } else {
        m_chartLayout->addWidget(view);
    }
    m_chartView = view;
    m_chartView->setToolTip(warnings.join(QLatin1Char('\n')));

    m_table->setHorizontalHeaderLabels(
        {tr("Method"), tr("Setting"), tr("Backend"), tr("Seconds"), QualityChart::metricTitle(options.metric)});
    m_table->setRowCount(int(m_records.size()));
    for (int row = 0; row < int(m_records.size()); ++row) {
        const QualityRecord& r = m_records[std::size_t(row)];
        auto set = [&](int column, const QString& text, bool number) {
            auto* item = new QTableWidgetItem(text);
            if (number)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_table->setItem(row, column, item);
        };
        set(ColumnMethod, QString::fromStdString(r.method), false);
        set(ColumnSetting, QString::fromStdString(r.setting), false);
        set(ColumnBackend, QString::fromStdString(r.backend), false);
        set(ColumnSeconds, QString::number(r.seconds, 'f', 4), true);
        set(ColumnError, QString::number(QualityChart::errorOf(r, options.metric), 'g', 4), true);
    }
    updateButtons();
}

void ChartsDock::updateButtons()
{
    const bool running = m_job->isRunning();
    m_measure->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_mode->setEnabled(!running);
    m_size->setEnabled(!running);
    m_referenceSpp->setEnabled(!running);
    m_saveJson->setEnabled(!m_records.empty());
    m_savePng->setEnabled(!m_records.empty());
}

QString ChartsDock::saveRecords(const QString& path) const
{
    return QString::fromStdString(QualityJson::write(QFile::encodeName(path).toStdString(), m_records));
}

QString ChartsDock::saveChart(const QString& path) const
{
    QualityChartOptions options;
    options.metric = metric();
    QString error;
    return QualityChart::writePng(m_records, options, path, &error) ? QString() : error;
}

} // namespace lucent
