#include "PathTraceSession.h"

#include "bvh/SceneBvh.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <QMetaObject>

#include <chrono>
#include <exception>

namespace lucent {

struct PathTraceSession::Job
{
    RenderScene scene;
    RenderCamera camera;
    int width = 0, height = 0;
    PathTraceSettings settings;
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
                             const PathTraceSettings& settings)
{
    auto job = std::make_unique<Job>();
    job->scene = std::move(scene);
    job->camera = camera;
    job->width = std::max(1, width);
    job->height = std::max(1, height);
    job->settings = settings;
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
    std::unique_ptr<Job> job;
    std::unique_ptr<SceneBvh> bvh;
    std::unique_ptr<PathTraceScene> prepared;
    std::unique_ptr<CpuPathTracer> tracer;
    double traced = 0.0;
    bool done = false;
    while (!m_quit.load()) {
        {
            std::unique_lock lock(m_mutex);
            // Sleep while there is nothing new and the current job is paused, finished or absent.
            m_wake.wait(lock, [&] {
                const bool canTrace = tracer && !done && !m_paused.load();
                return m_quit.load() || m_pending || m_cancel.load() || canTrace;
            });
            if (m_quit.load())
                break;
            // A new job, or stop() (cancel without one): the current job goes either way; the
            // tracer is dropped under the lock, so start() and stop() never cancel a dead one.
            if (m_pending || m_cancel.load()) {
                m_cancel.store(false);
                m_active = nullptr;
                tracer.reset();
                prepared.reset();
                bvh.reset();
                job = std::move(m_pending);
                traced = 0.0;
                done = false;
                if (!job) {
                    m_busy.store(false);
                    continue;
                }
            }
        }
        if (!job)
            continue;
        m_busy.store(true);
        try {
            if (!tracer) {
                bvh = std::make_unique<SceneBvh>(SceneBvhOptions{BvhQuality::High});
                bvh->build(job->scene);
                prepared = std::make_unique<PathTraceScene>(job->scene, *bvh, job->settings);
                tracer = std::make_unique<CpuPathTracer>(*prepared, job->camera, job->width, job->height, job->settings);
                std::lock_guard lock(m_mutex);
                m_active = tracer.get();
                if (m_cancel.load()) // start() or stop() came while the scene was prepared
                    continue;
            }
            const auto start = Clock::now();
            const bool complete = tracer->renderPass();
            traced += std::chrono::duration<double>(Clock::now() - start).count();
            if (!complete)
                continue; // cancelled: a new job or stop() is waiting
            const Film& film = tracer->film();
            PathTraceFrame frame;
            frame.width = film.width();
            frame.height = film.height();
            frame.samples = film.samples();
            frame.seconds = traced;
            frame.samplesPerSecond = traced > 0.0 ? double(film.samples()) / traced : 0.0;
            frame.megaRaysPerSecond = traced > 0.0 ? double(tracer->rayCount()) / traced * 1e-6 : 0.0;
            frame.radiance = film.radianceImage();
            frame.albedo = film.albedoImage();
            frame.normal = film.normalImage();
            frame.depth = film.depthImage();
            frame.generation = job->generation;
            const int target = m_targetSamples.load();
            const double limit = m_timeLimit.load();
            done = (target > 0 && film.samples() >= target) || (limit > 0.0 && traced >= limit);
            {
                std::lock_guard lock(m_mutex);
                m_frame = std::move(frame);
            }
            QMetaObject::invokeMethod(this, &PathTraceSession::frameReady, Qt::QueuedConnection);
            if (done) {
                m_busy.store(false);
                QMetaObject::invokeMethod(this, &PathTraceSession::finished, Qt::QueuedConnection);
            }
        } catch (const std::exception& e) {
            tracer.reset();
            job.reset();
            m_busy.store(false);
            const QString message = QString::fromUtf8(e.what());
            QMetaObject::invokeMethod(this, [this, message] { emit failed(message); }, Qt::QueuedConnection);
        }
    }
    m_busy.store(false);
}

} // namespace lucent
