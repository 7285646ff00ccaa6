#pragma once
// Runs the CPU path tracer for the path-trace dock on a worker thread: a snapshot of the scene
// and camera goes in, the accumulating film comes out a pass at a time (frameReady, queued to
// the owner's thread). A new start() cancels the running pass and begins from zero, so the image
// resets exactly when the scene or the camera changes. Stops by itself at the target samples or
// the time limit; pause keeps the film, resume continues it.

#include "pathtrace/PathTraceSettings.h"
#include "scene/RenderScene.h"

#include <QObject>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace lucent {

class CpuPathTracer;

/// One published state of the film: means so far, rows top-down, interleaved RGB floats.
struct PathTraceFrame
{
    int width = 0, height = 0;
    int samples = 0;
    double seconds = 0.0;          ///< tracing time so far (pauses excluded)
    double samplesPerSecond = 0.0; ///< passes per second of tracing
    double megaRaysPerSecond = 0.0;
    std::vector<float> radiance, albedo, normal, depth;
    std::uint64_t generation = 0; ///< which start() it belongs to
};

class PathTraceSession : public QObject
{
    Q_OBJECT
public:
    explicit PathTraceSession(QObject* parent = nullptr);
    ~PathTraceSession() override;

    /// Starts over with this scene, camera and image size (the old pass is cancelled).
    void start(RenderScene scene, const RenderCamera& camera, int width, int height, const PathTraceSettings& settings);
    void setPaused(bool paused);
    bool paused() const { return m_paused.load(); }
    /// 0: no limit. Reaching either stops tracing (the film stays).
    void setTargetSamples(int samples) { m_targetSamples.store(samples); wake(); }
    void setTimeLimit(double seconds) { m_timeLimit.store(seconds); wake(); }
    /// Stops the worker (the last frame stays available).
    void stop();
    bool running() const { return m_busy.load(); }

    /// The newest frame (copied out under a lock).
    PathTraceFrame latestFrame() const;

signals:
    /// A pass finished: latestFrame() has it. Queued: it arrives on the owner's thread.
    void frameReady();
    /// Tracing stopped by itself (target samples or time limit reached).
    void finished();
    /// The scene could not be prepared or traced.
    void failed(const QString& message);

private:
    struct Job;
    void run();
    void wake();

    std::thread m_worker;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::unique_ptr<Job> m_pending; ///< the next job the worker takes (guarded by m_mutex)
    CpuPathTracer* m_active = nullptr; ///< the worker's tracer, to cancel its pass (guarded by m_mutex)
    PathTraceFrame m_frame;         ///< guarded by m_mutex
    std::atomic<bool> m_quit{false}, m_paused{false}, m_busy{false}, m_cancel{false};
    std::atomic<int> m_targetSamples{0};
    std::atomic<double> m_timeLimit{0.0};
    std::uint64_t m_generation = 0; ///< owner thread only
};

} // namespace lucent
