#pragma once
// The Charts dock (#8): speed against accuracy for the open scene as the viewport sees it. Measure
// runs `lucent bench quality` (QualityBenchJob) on a copy of the document, looking through the
// viewport's camera, and shows the error of every method and setting against its render time
// as a log-log chart (QualityChart) and a table. The measurement runs in a child process: the
// editor stays usable, Cancel stops it. The results stay when the scene is edited, marked stale,
// until the next measurement; they can be saved as JSON records or as a PNG of the chart. Its
// choices (quick or full, size, reference samples, metric) are remembered in QSettings.

#include "quality/QualityChart.h"
#include "quality/QualityRecord.h"
#include "scene/RenderScene.h"

#include <QDockWidget>
#include <QString>

#include <vector>

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QVBoxLayout;

namespace lucent {

class Document;
class QualityBenchJob;
class Viewport;

class ChartsDock : public QDockWidget
{
    Q_OBJECT
public:
    enum Column { ColumnMethod, ColumnSetting, ColumnBackend, ColumnSeconds, ColumnError, ColumnCount };

    ChartsDock(Viewport* viewport, Document* document, QWidget* parent = nullptr);

    QualityBenchJob* job() const { return m_job; }
    /// The records shown (the last successful measurement's).
    const std::vector<QualityRecord>& records() const { return m_records; }
    /// The scene was edited after the records shown were measured.
    bool isStale() const { return m_stale; }
    /// The viewport's view moved since the shown results were measured through it.
    bool viewMoved() const { return m_viewMoved; }
    QualityMetric metric() const;
    QString statusText() const;
    /// The live chart (a QChartView), rebuilt when the records or the metric change.
    QWidget* chartView() const { return m_chartView; }
    QTableWidget* table() const { return m_table; }
    QPushButton* measureButton() const { return m_measure; }
    QPushButton* cancelButton() const { return m_cancel; }
    QComboBox* modeBox() const { return m_mode; }
    QComboBox* sizeBox() const { return m_size; }
    QComboBox* metricBox() const { return m_metric; }
    QSpinBox* referenceBox() const { return m_referenceSpp; }
    /// Where references are cached; empty (the default): the bench's own cache folder.
    void setCacheDir(const QString& dir) { m_cacheDir = dir; }

    /// Writes the records as QualityJson / the chart as a PNG; returns the error, empty on success.
    QString saveRecords(const QString& path) const;
    QString saveChart(const QString& path) const;

public slots:
    /// Measures the document's scene through the viewport's camera with the dock's settings.
    void measure();
    void cancel();

signals:
    /// A measurement ended (after the dock showed its outcome).
    void measurementFinished(bool ok);

private:
    void onProgress(int done, int total, const QString& label);
    void onFinished(bool ok, const QString& message);
    void onSceneEdited();
    void showRecords();
    void updateButtons();
    void setStatus(const QString& text);
    QString summary() const;

    Viewport* m_viewport;
    Document* m_document;
    QualityBenchJob* m_job;
    QPushButton* m_measure = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_saveJson = nullptr;
    QPushButton* m_savePng = nullptr;
    QComboBox* m_mode = nullptr;
    QComboBox* m_size = nullptr;
    QComboBox* m_metric = nullptr;
    QSpinBox* m_referenceSpp = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QVBoxLayout* m_chartLayout = nullptr;
    QWidget* m_chartView = nullptr;
    QTableWidget* m_table = nullptr;
    QString m_cacheDir;

    std::vector<QualityRecord> m_records;
    bool m_stale = false;
    bool m_editedWhileMeasuring = false;
    bool m_viewMoved = false;
    RenderCamera m_runningView, m_measuredView; ///< what the running and the shown measurement look through
    QString m_measuredWhat; ///< "quick, 320x180, 256 spp reference, through the viewport's view"
    double m_measuredSeconds = 0.0;
    QString m_runningWhat;
    qint64 m_startedMs = 0;
};

} // namespace lucent
