#include "PathTraceSession.h"

#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/GpuPathTraceSupport.h"
#include "pathtrace/GpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <glad/gl.h>

#include <QCoreApplication>
#include <QMetaObject>

#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace lucent {

namespace {

/// GPU passes are queued and timed in batches this long between published frames: one pass
/// takes milliseconds, and a frame's download and display cost more than that.
constexpr double kGpuFrameSeconds = 0.1;

/// The worker's GL context, made on first need and kept for the session (making one costs
/// tens of milliseconds and, on some drivers, much memory).
struct WorkerContext
{
    std::unique_ptr<EglContext> context;
    std::string missing; ///< why the GPU path tracer cannot run; empty when it can
    std::string description;
    bool tried = false;

    const std::string& ensure()
    {
        if (tried)
            return missing;
        tried = true;
        try {
            context = std::make_unique<EglContext>();
            description = context->description();
            missing = gpuPathTracerMissing();
        } catch (const std::exception& e) {
            missing = std::string("no headless OpenGL 4.5 context (") + e.what() + ")";
        }
        if (!missing.empty())
            context.reset();
        return missing;
    }
};

} // namespace

struct PathTraceSession::Job
{
    RenderScene scene;
    RenderCamera camera;
    int width = 0, height = 0;
    PathTraceSettings settings;
    PathTraceBackend backend = PathTraceBackend::Cpu;
    std::filesystem::path shaderRoot; ///< for the GPU backend
    std::uint64_t generation = 0;
};

PathTraceSession::PathTraceSession(QObject* parent) : QObject(parent)
{
    m_worker = std::thread([this] { run(); });
}

PathTraceSession::~PathTraceSession()
{
    m_quit.store(true);
    {
        std::lock_guard lock(m_mutex);
        m_cancel.store(true);
        if (m_active)
            m_active->cancel();
        m_wake.notify_all();
    }
    m_worker.join();
}

void PathTraceSession::wake()
{
    std::lock_guard lock(m_mutex);
    m_wake.notify_all();
}

void PathTraceSession::start(RenderScene scene, const RenderCamera& camera, int width, int height,
                             const PathTraceSettings& settings, PathTraceBackend backend)
{
    auto job = std::make_unique<Job>();
    job->scene = std::move(scene);
    job->camera = camera;
    job->width = std::max(1, width);
    job->height = std::max(1, height);
    job->settings = settings;
    job->backend = backend;
    if (backend == PathTraceBackend::Gpu)
        job->shaderRoot = findShaderRoot(QCoreApplication::applicationDirPath().toStdString());
    job->generation = ++m_generation;
    {
        std::lock_guard lock(m_mutex);
        m_pending = std::move(job);
        m_cancel.store(true); // the worker takes this job next
        if (m_active)
            m_active->cancel(); // the running pass ends early
        m_wake.notify_all();
    }
}

void PathTraceSession::probeGpu()
{
    m_probe.store(true);
    wake();
}

void PathTraceSession::setPaused(bool paused)
{
    m_paused.store(paused);
    wake();
}

void PathTraceSession::stop()
{
    std::lock_guard lock(m_mutex);
    m_pending.reset();
    m_cancel.store(true);
    if (m_active)
        m_active->cancel();
    m_wake.notify_all();
}

PathTraceFrame PathTraceSession::latestFrame() const
{
    std::lock_guard lock(m_mutex);
    return m_frame;
}

void PathTraceSession::run()
{
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    WorkerContext gl;
    std::unique_ptr<Job> job;
    std::unique_ptr<SceneBvh> bvh;
    std::unique_ptr<PathTraceScene> prepared;
    std::unique_ptr<CpuPathTracer> tracer;
    std::unique_ptr<GpuPathTracer> gpuTracer;
    double traced = 0.0;
    int samples = 0;        ///< in the current job's film
    bool announced = false; ///< finished() sent for the current stop
    // Whether the target or time limit is reached, as they are now: raising either goes on.
    auto reached = [&](int n, double seconds) {
        const int target = m_targetSamples.load();
        const double limit = m_timeLimit.load();
        return (target > 0 && n >= target) || (limit > 0.0 && seconds >= limit);
    };
    auto dropJob = [&] {
        tracer.reset();
        gpuTracer.reset(); // GL objects: deleted while the worker's context is current
        prepared.reset();
        bvh.reset();
    };
    // The current job's end, once: not busy, and finished() for its owner.
    auto announceFinished = [&] {
        announced = true;
        m_busy.store(false);
        // Delivered later on the owner's thread: by then a start() may have begun another
        // trace, whose end this is not.
        QMetaObject::invokeMethod(
            this, [this, generation = job->generation] {
                if (generation == m_generation)
                    emit finished();
            },
            Qt::QueuedConnection);
    };
    while (!m_quit.load()) {
        {
            std::unique_lock lock(m_mutex);
            // Sleep while there is nothing new and the current job is paused, finished or absent.
            // A limit set to what the film already has (while paused, or between two passes)
            // ends the job without another pass, and says so again even if it had finished:
            // that wakes the worker too.
            m_wake.wait(lock, [&] {
                const bool hasTracer = tracer || gpuTracer;
                const bool canTrace = hasTracer && !reached(samples, traced) && !m_paused.load();
                const bool endsNow = hasTracer && (!announced || m_limitsChanged.load()) && reached(samples, traced);
                return m_quit.load() || m_pending || m_cancel.load() || m_probe.load() || canTrace || endsNow;
            });
            if (m_limitsChanged.exchange(false))
                announced = false;
            if (m_quit.load())
                break;
            // A new job, or stop() (cancel without one): the current job goes either way; the
            // tracer is dropped under the lock, so start() and stop() never cancel a dead one.
            if (m_pending || m_cancel.load()) {
                m_cancel.store(false);
                m_active = nullptr;
                dropJob();
                job = std::move(m_pending);
                traced = 0.0;
                samples = 0;
                announced = false;
                if (!job)
                    m_busy.store(false);
            }
        }
        if (m_probe.exchange(false)) {
            const bool available = gl.ensure().empty();
            const QString detail = QString::fromStdString(available ? gl.description : gl.missing);
            QMetaObject::invokeMethod(this, [this, available, detail] { emit gpuProbed(available, detail); },
                                      Qt::QueuedConnection);
        }
        if (!job)
            continue;
        if ((tracer || gpuTracer) && reached(samples, traced)) {
            if (!announced)
                announceFinished(); // the target came down to what the film has
            continue;
        }
        if ((tracer || gpuTracer) && m_paused.load())
            continue; // woken by the probe while paused
        m_busy.store(true);
        announced = false; // a raised target goes on: its end is announced again
        try {
            if (!tracer && !gpuTracer) {
                const bool gpu = job->backend == PathTraceBackend::Gpu;
                if (gpu && !gl.ensure().empty())
                    throw std::runtime_error(gl.missing);
                SceneBvhOptions bvhOptions{BvhQuality::High};
                bvhOptions.mergeForCpu = !gpu; // the CPU tracer walks merged world-space trees
                bvh = std::make_unique<SceneBvh>(bvhOptions);
                bvh->build(job->scene);
                prepared = std::make_unique<PathTraceScene>(job->scene, *bvh, job->settings);
                if (gpu)
                    gpuTracer = std::make_unique<GpuPathTracer>(*prepared, job->camera, job->width, job->height,
                                                                job->settings, job->shaderRoot);
                else
                    tracer = std::make_unique<CpuPathTracer>(*prepared, job->camera, job->width, job->height,
                                                             job->settings);
                std::lock_guard lock(m_mutex);
                m_active = tracer.get();
                if (m_cancel.load()) // start() or stop() came while the scene was prepared
                    continue;
            }
            std::optional<Film> gpuFilm;
            const auto start = Clock::now();
            if (gpuTracer) {
                // Passes until a frame's worth of time, each waited for (so the time is the GPU's).
                do {
                    gpuTracer->renderPass();
                    glFinish();
                } while (since(start) < kGpuFrameSeconds && !reached(gpuTracer->samples(), traced + since(start)) &&
                         !m_cancel.load() && !m_paused.load() && !m_quit.load());
                traced += since(start);
                if (m_cancel.load())
                    continue; // a new job or stop() is waiting
                gpuFilm = gpuTracer->film();
            } else {
                const bool complete = tracer->renderPass();
                traced += since(start);
                if (!complete)
                    continue; // cancelled: a new job or stop() is waiting
            }
            const Film& film = gpuFilm ? *gpuFilm : tracer->film();
            PathTraceFrame frame;
            frame.width = film.width();
            frame.height = film.height();
            frame.samples = film.samples();
            frame.seconds = traced;
            frame.samplesPerSecond = traced > 0.0 ? double(film.samples()) / traced : 0.0;
            frame.megaRaysPerSecond = tracer && traced > 0.0 ? double(tracer->rayCount()) / traced * 1e-6 : 0.0;
            frame.radiance = film.radianceImage();
            frame.albedo = film.albedoImage();
            frame.normal = film.normalImage();
            frame.depth = film.depthImage();
            frame.emission = film.emissionImage();
            frame.luminanceVariance = film.luminanceVarianceImage();
            frame.heat = film.heatImage();
            frame.backend = job->backend;
            frame.generation = job->generation;
            samples = film.samples();
            m_limitsChanged.store(false); // `done` reads the limits as they are from here on
            const bool done = reached(samples, traced);
            {
                std::lock_guard lock(m_mutex);
                m_frame = std::move(frame);
            }
            QMetaObject::invokeMethod(this, &PathTraceSession::frameReady, Qt::QueuedConnection);
            if (done)
                announceFinished();
        } catch (const std::exception& e) {
            {
                std::lock_guard lock(m_mutex);
                m_active = nullptr; // before the tracer goes: start() may be cancelling it
            }
            dropJob();
            job.reset();
            m_busy.store(false);
            const QString message = QString::fromUtf8(e.what());
            QMetaObject::invokeMethod(this, [this, message] { emit failed(message); }, Qt::QueuedConnection);
        }
    }
    m_busy.store(false);
    std::lock_guard lock(m_mutex);
    m_active = nullptr;
    dropJob(); // before the context goes
}

} // namespace lucent
