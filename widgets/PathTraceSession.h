#pragma once
// Runs a path tracer for the path-trace dock on a worker thread: a snapshot of the scene and
// camera goes in, the accumulating film comes out a pass at a time (frameReady, queued to the
// owner's thread). A new start() cancels the running pass and begins from zero, so the image
// resets exactly when the scene or the camera changes. Stops by itself at the target samples or
// the time limit; pause keeps the film, resume continues it.
//
// The GPU backend runs GpuPathTracer on the same worker thread, on a headless EGL context of its
// own made there (the viewport's context belongs to the GUI thread): probeGpu() makes it and
// says whether it can run the path tracer; it lives until the session ends. GPU passes are
// queued whole and cannot be cut short: a cancel takes effect after the pass in flight, and
// frames are published every 100 ms of passes rather than after each one.
//
// Both threads load GL functions into glad's one set of pointers (the viewport through Qt, the
// worker through EGL): with libglvnd both hand out the same dispatch entry points, which call
// into whichever context is current on the calling thread.

#include "pathtrace/PathTraceSettings.h"
#include "scene/RenderScene.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace lucent {

class CpuPathTracer;

enum class PathTraceBackend { Cpu, Gpu };

/// One published state of the film: means so far, rows top-down, interleaved RGB floats.
struct PathTraceFrame
{
    int width = 0, height = 0;
    int samples = 0;
    double seconds = 0.0;          ///< tracing time so far (pauses excluded)
    double samplesPerSecond = 0.0; ///< passes per second of tracing
    double megaRaysPerSecond = 0.0; ///< 0 where the backend does not count rays (the GPU)
    std::vector<float> radiance, albedo, normal, depth;
    std::vector<float> emission; ///< the directly seen emission within radiance (the denoiser leaves it out)
    std::vector<float> luminanceVariance; ///< Film::luminanceVarianceImage: how noisy each pixel still is
    std::vector<float> heat; ///< nodes and triangles per pixel; empty unless settings.traversalHeat
    PathTraceBackend backend = PathTraceBackend::Cpu;
    std::uint64_t generation = 0; ///< which start() it belongs to
};

class PathTraceSession : public QObject
{
    Q_OBJECT
public:
    explicit PathTraceSession(QObject* parent = nullptr);
    ~PathTraceSession() override;

    /// Starts over with this scene, camera and image size (the old pass is cancelled).
    void start(RenderScene scene, const RenderCamera& camera, int width, int height, const PathTraceSettings& settings,
               PathTraceBackend backend = PathTraceBackend::Cpu);
    /// Makes the worker's GL context (once) and answers with gpuProbed.
    void probeGpu();
    void setPaused(bool paused);
    bool paused() const { return m_paused.load(); }
    /// 0: no limit. Reaching either stops tracing (the film stays).
    /// A limit set to what the film already has ends the trace at once, with finished() again.
    void setTargetSamples(int samples)
    {
        m_targetSamples.store(samples);
        limitsChanged();
    }
    void setTimeLimit(double seconds)
    {
        m_timeLimit.store(seconds);
        limitsChanged();
    }
    /// Stops the worker (the last frame stays available).
    void stop();
    bool running() const { return m_busy.load(); }

    /// The newest frame (copied out under a lock).
    PathTraceFrame latestFrame() const;

signals:
    /// A pass finished: latestFrame() has it. Queued: it arrives on the owner's thread.
    void frameReady();
    /// Tracing stopped by itself (target samples or time limit reached); only for the trace of
    /// the latest start(), never one a restart replaced.
    void finished();
    /// The scene could not be prepared or traced.
    void failed(const QString& message);
    /// The answer to probeGpu(): whether the GPU backend can run; `detail` names the context
    /// ("4.5 (Core Profile) Mesa ... on llvmpipe ...") or says what is missing.
    void gpuProbed(bool available, const QString& detail);

private:
    struct Job;
    void run();
    void wake();
    /// The worker looks at the limits again (a finished trace may say so again).
    void limitsChanged()
    {
        m_limitsChanged.store(true);
        wake();
    }

    std::thread m_worker;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::unique_ptr<Job> m_pending; ///< the next job the worker takes (guarded by m_mutex)
    CpuPathTracer* m_active = nullptr; ///< the worker's CPU tracer, to cancel its pass (guarded by m_mutex)
    PathTraceFrame m_frame;         ///< guarded by m_mutex
    std::atomic<bool> m_quit{false}, m_paused{false}, m_busy{false}, m_cancel{false}, m_probe{false};
    std::atomic<bool> m_limitsChanged{false}; ///< a target or time limit was set since the worker looked
    std::atomic<int> m_targetSamples{0};
    std::atomic<double> m_timeLimit{0.0};
    std::uint64_t m_generation = 0; ///< owner thread only
};

} // namespace lucent
