#pragma once
// The voxel-grid dock: VXGI's grid settings as undoable edits (bounds, resolution, mips,
// bounces), its size, memory and occupancy, a ray-marched view of a chosen level and channel
// from the viewport camera, a slice view, and the grid's box drawn over the viewport.

#include "VoxelBoundsHandles.h"
#include "VoxelGridImage.h"
#include "scene/RenderScene.h"

#include <QDockWidget>
#include <QPointer>

#include <cstdint>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace lucent {

class Document;
class Vec3Edit;
class Viewport;
struct VoxelGridSettings;

class VoxelGridDock : public QDockWidget
{
    Q_OBJECT
public:
    VoxelGridDock(Viewport* viewport, Document* document, QWidget* parent = nullptr);
    ~VoxelGridDock() override;

    /// The picture shown (for tests); null until VXGI has voxelized.
    const QImage& image() const { return m_image; }
    /// What the figures line says (size, voxel size, memory, occupancy).
    QString figures() const;
    /// Reads the grid back and redraws the picture and figures now.
    void refresh();
    /// The box's face handles in the viewport (active while the dock is shown and the option on).
    VoxelBoundsHandles& handles() { return *m_handles; }

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void pushGrid(const VoxelGridSettings& grid, int interaction = 0);
    void syncFromDocument();
    void updateBoxLines();
    void scheduleRefresh();

    QPointer<Viewport> m_viewport; ///< the main window may destroy the viewport first
    Document* m_document;
    QSpinBox* m_resolution;
    QCheckBox* m_automatic;
    Vec3Edit* m_min;
    Vec3Edit* m_max;
    QCheckBox* m_anisotropic;
    QCheckBox* m_follow;
    QCheckBox* m_editInViewport;
    std::unique_ptr<VoxelBoundsHandles> m_handles;
    QSpinBox* m_bounces;
    QLabel* m_figures;
    QComboBox* m_mode;      ///< ray march or slice
    QComboBox* m_channel;   ///< radiance or opacity
    QSpinBox* m_level;
    QComboBox* m_direction; ///< which anisotropic chain (levels >= 1)
    QComboBox* m_axis;      ///< slice axis
    QSlider* m_slice;
    QLabel* m_view;
    QImage m_image;
    double m_occupancy = -1.0; ///< share of level 0 voxels occupied, -1: not read yet
    std::uint64_t m_occupancyGeneration = ~std::uint64_t(0); ///< the voxelization it was read from
    bool m_refreshPending = false;
};

} // namespace lucent
