#pragma once
// The path-trace dock: a converging, physically based image of the viewport's view, traced on the
// CPU or the GPU (PathTraceSession) while the user works. It starts over exactly when the scene,
// the camera or the backend changes, shows samples, samples per second and time, stops at a
// target sample count or time limit, pauses and resumes, shows the albedo, normal and depth
// images the denoiser uses and the BVH traversal heat, denoises on request (OIDN when installed,
// else the edge-avoiding filter) and saves EXR or PNG.
//
// The GPU choice is offered once the session's worker has made its headless GL context and found
// it fit (asked when the dock is first shown); until then, or where it is not, the CPU traces
// and the choice is disabled with the reason as its tooltip. The choice is kept in QSettings
// (pathTrace/backend). The heat is counted only while its view is chosen: choosing it restarts
// a trace that did not count it (on the CPU the count costs a second traversal per camera ray).
// "Sort rays" (GPU only, kept as pathTrace/sortRays) orders the live paths by their next ray
// between bounces (GpuPathTracer): the image is the same, only the GPU's coherence changes.

#include "PathTraceDisplay.h"
#include "PathTraceSession.h"

#include <QDockWidget>
#include <QImage>
#include <QThreadPool>
#include <QTimer>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QToolButton;

namespace lucent {

class Denoiser;
class HeatLegend;
class Document;
class Viewport;
class PathTraceImageView;

class PathTraceDock : public QDockWidget
{
    Q_OBJECT
public:
    PathTraceDock(Viewport* viewport, Document* document, QWidget* parent = nullptr);
    ~PathTraceDock() override;

    PathTraceSession& session() { return m_session; }
    /// Tracing wanted (the Run button); it only traces while the dock is visible too.
    void setRunning(bool run);
    bool isRunning() const;
    void restart();
    void setTargetSamples(int samples);
    void setView(PathTraceLayer layer);
    void setDenoise(bool on);
    /// The backend wanted (kept in QSettings); the GPU is used once and while it is available.
    void setBackend(PathTraceBackend backend);
    /// The backend of the trace running or last run.
    PathTraceBackend tracedBackend() const { return m_tracedBackend; }
    /// GPU ray sorting wanted (kept in QSettings); a GPU trace restarts with it.
    void setSortRays(bool on);
    bool sortRays() const;
    /// Whether the trace running or last run sorts its rays (a GPU trace with sorting wanted).
    bool tracedSortRays() const { return m_tracedSortRays; }
    /// The checkbox is shown while the GPU is the backend chosen.
    bool sortRaysOffered() const;
    enum class GpuState { Unknown, Probing, Available, Missing };
    GpuState gpuState() const { return m_gpuState; }
    /// The GPU's context ("4.5 (Core Profile) Mesa ...") or why it cannot be used.
    QString gpuDetail() const { return m_gpuDetail; }
    /// The backend selector's GPU entry: enabled and its tooltip (what the user sees).
    bool gpuChoiceEnabled() const;
    QString gpuChoiceToolTip() const;
    /// The image size traced: the view's size in pixels, at most `maxWidth` wide (0: no cap).
    void setMaxWidth(int pixels);
    /// The image on screen (tonemapped beauty, denoised or an AOV).
    QImage displayedImage() const { return m_displayed; }
    /// EXR: the linear radiance (denoised when Denoise is on), exposure 1, no tonemapping; other
    /// extensions: the displayed image. Returns an error message, empty on success.
    QString saveImage(const QString& path) const;
    /// Samples in the last frame shown.
    int shownSamples() const { return m_frame.samples; }
    /// Which start() the shown frame belongs to (PathTraceFrame::generation).
    std::uint64_t shownGeneration() const { return m_frame.generation; }
    QString statusText() const;

signals:
    void imageUpdated();

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void scheduleRestart();
    void startNow();
    void pollCamera();
    void onFrame();
    void refreshDisplay();
    void requestDenoise();
    QSize traceSize() const;
    PathTraceLayer currentLayer() const;
    void onGpuProbed(bool available, const QString& detail);
    void onFailed(const QString& message);
    void updateBackendChoice();
    void updateLegend();

    Viewport* m_viewport;
    Document* m_document;
    PathTraceSession m_session;
    PathTraceImageView* m_image = nullptr;
    QToolButton* m_run = nullptr;
    QPushButton* m_restart = nullptr;
    QPushButton* m_save = nullptr;
    QSpinBox* m_target = nullptr;
    QDoubleSpinBox* m_timeLimit = nullptr;
    QComboBox* m_viewBox = nullptr;
    QComboBox* m_backendBox = nullptr;
    HeatLegend* m_legend = nullptr; ///< the heat view's colour ramp with its ends
    QCheckBox* m_denoise = nullptr;
    QCheckBox* m_sortRays = nullptr;
    QLabel* m_status = nullptr;
    QTimer m_restartTimer, m_cameraTimer;
    std::optional<RenderCamera> m_tracedCamera, m_polledCamera;
    QSize m_tracedSize, m_polledSize;
    int m_maxWidth = 960;
    PathTraceFrame m_frame;
    std::vector<float> m_denoised; ///< for m_denoisedSamples of m_frame's generation
    int m_denoisedSamples = -1;
    std::uint64_t m_denoisedGeneration = 0;
    bool m_denoiseBusy = false;
    QString m_denoiseMethod;
    std::unique_ptr<Denoiser> m_denoiser; ///< used on m_pool's thread only
    QThreadPool m_pool; ///< the denoiser's thread: ours, so it ends before the dock does
    QImage m_displayed;
    bool m_finished = false;
    bool m_wantGpu = false;          ///< the user's choice (QSettings)
    GpuState m_gpuState = GpuState::Unknown;
    QString m_gpuDetail;
    bool m_startAfterProbe = false;  ///< a start waits for the probe (the GPU is wanted)
    PathTraceBackend m_tracedBackend = PathTraceBackend::Cpu;
    bool m_tracedHeat = false;       ///< the running trace counts the heat
    bool m_tracedSortRays = false;   ///< the running trace sorts its rays (GPU)
    bool m_tracedAtmosphere = false; ///< the running trace's environment is the atmosphere's sky
};

} // namespace lucent
