#pragma once
// Help > Memory Report: the viewport's MemoryReport as a table (subsystem, CPU MiB, GPU MiB,
// totals) and geometry + BVH bytes per triangle. It refreshes after every frame the viewport
// draws (a scene change repaints it, so the table follows the open document) and on Refresh.

#include "MemoryReport.h"

#include <QDialog>

class QLabel;
class QTableWidget;

namespace lucent {

class Viewport;

class MemoryReportDialog : public QDialog
{
    Q_OBJECT
public:
    explicit MemoryReportDialog(Viewport* viewport, QWidget* parent = nullptr);
    /// Reads the viewport's report into the table now.
    void refresh();
    const MemoryReport& report() const { return m_report; }
    /// MemoryReport::label, translated.
    static QString subsystemName(MemorySubsystem s);

private:
    Viewport* m_viewport;
    MemoryReport m_report;
    QTableWidget* m_table;
    QLabel* m_summary;
};

} // namespace lucent
