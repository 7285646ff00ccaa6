#pragma once
// The BVH dock: the scene's acceleration structure for a user checking why a scene traces
// slowly. A table of every BLAS (one per mesh in use) and the TLAS with their size, depth, SAH
// cost and build time; the node boxes of a depth range drawn over the viewport (every mesh,
// the selected node's mesh, or the TLAS), coloured by depth and capped; and a traversal-heat
// image of the viewport's view (nodes per camera ray, the path tracer's heat AOV and ramp).
//
// Everything heavy runs on the dock's own worker thread from a snapshot of the viewport's
// RenderScene (BvhInspection): the trees are rebuilt when the scene changes while the dock is
// shown (or when it is next shown), the heat when the scene or the camera changed. A result
// that a newer request overtook is dropped. Hidden, the dock draws nothing and computes nothing.

#include "BvhBoxOverlay.h"
#include "BvhInspection.h"

#include <QDockWidget>
#include <QImage>
#include <QThreadPool>
#include <QTimer>

#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace lucent {

class Document;
class HeatLegend;
class PathTraceImageView;
class Viewport;

class BvhDock : public QDockWidget
{
    Q_OBJECT
public:
    /// Boxes drawn at most; past it the shallowest are kept and the status says how many.
    static constexpr std::size_t kBoxCap = 20000;
    /// Width of the heat image in pixels; its height follows the viewport's aspect ratio.
    static constexpr int kHeatWidth = 256;
    /// The table's columns.
    enum Column { ColumnName, ColumnInstances, ColumnTriangles, ColumnNodes, ColumnLeaves, ColumnDepth, ColumnSah,
                  ColumnBuildMs, ColumnCount };

    BvhDock(Viewport* viewport, Document* document, QWidget* parent = nullptr);
    ~BvhDock() override;

    /// The trees shown (null before the first build finished).
    std::shared_ptr<const BvhInspection> inspection() const { return m_inspection; }
    /// A build was asked for and has not come back yet.
    bool isBuilding() const { return m_building; }
    QTableWidget* table() const { return m_table; }
    QString statusText() const;

    void setBoxesShown(bool on);
    void setDepthRange(int minDepth, int maxDepth);
    void setBoxScope(BvhBoxScope scope);
    /// What the viewport was last given (empty while hidden or off).
    const std::vector<OverlayVertex>& overlayLines() const { return m_boxes.lines; }
    std::size_t boxesDrawn() const { return m_boxes.drawn; }
    std::size_t boxesInRange() const { return m_boxes.inRange; }
    QString boxStatusText() const;

    /// Computes the heat of the viewport's current view (the Update button).
    void updateHeat();
    bool isHeatBusy() const { return m_heatBusy; }
    /// Nodes and triangles per pixel of the last heat (two floats each), and its false colour.
    const std::vector<float>& heat() const { return m_heat; }
    QImage heatImage() const { return m_heatImage; }
    QString heatStatusText() const;

signals:
    /// A build came back and is shown.
    void built();
    /// A heat image came back and is shown.
    void heatUpdated();

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void scheduleBuild();
    void startBuild();
    void onBuilt(std::uint64_t generation, std::shared_ptr<const BvhInspection> inspection, const QString& error);
    void fillTable();
    void refreshBoxes();
    void clearBoxes();
    void updateDepthKey();
    void pollCamera();
    QSize heatSize() const;
    void onHeat(std::uint64_t generation, int width, int height, std::vector<float> heat);
    std::vector<QString> meshNames() const;

    Viewport* m_viewport;
    Document* m_document;
    QLabel* m_status = nullptr;
    QTableWidget* m_table = nullptr;
    QCheckBox* m_showBoxes = nullptr;
    QSpinBox* m_minDepth = nullptr;
    QSpinBox* m_maxDepth = nullptr;
    QComboBox* m_scope = nullptr;
    QLabel* m_depthKey = nullptr; ///< the colour of each depth in the range
    QLabel* m_boxStatus = nullptr;
    PathTraceImageView* m_heatView = nullptr;
    QPushButton* m_heatButton = nullptr;
    HeatLegend* m_legend = nullptr;
    QLabel* m_heatStatus = nullptr;

    QTimer m_buildTimer, m_cameraTimer;
    QThreadPool m_pool; ///< one thread: builds and heat images in request order
    /// The newest requests; the worker skips a job that is no longer the newest.
    std::atomic<std::uint64_t> m_buildWanted{0}, m_heatWanted{0};
    std::shared_ptr<const BvhInspection> m_inspection;
    QString m_buildError;
    bool m_building = false;
    bool m_sortChosen = false; ///< the first fill sorted the table
    bool m_stale = true; ///< the scene changed since the last build was asked for
    BvhBoxOverlay m_boxes;
    bool m_boxesSent = false; ///< the viewport holds our lines
    std::optional<RenderCamera> m_heatCamera; ///< the camera of the last heat asked for
    QSize m_heatSize;
    bool m_heatBusy = false;
    std::vector<float> m_heat;
    QImage m_heatImage;
};

} // namespace lucent
