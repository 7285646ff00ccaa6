#include "GpuTimer.h"

#include <algorithm>

namespace lucent::gl {

namespace {
double msBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
    return std::chrono::duration<double, std::milli>(b - a).count();
}
} // namespace

GpuTimer::GpuTimer(bool useQueries)
{
    if (useQueries) {
        GLint bits = 0;
        glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
        m_queries = bits > 0;
    }
    if (m_queries) {
        // Mesa's llvmpipe answers a context's first time-elapsed query with a time since boot:
        // an empty one is spent here.
        GLuint q = 0;
        glCreateQueries(GL_TIME_ELAPSED, 1, &q);
        glBeginQuery(GL_TIME_ELAPSED, q);
        glEndQuery(GL_TIME_ELAPSED);
        GLuint64 ns = 0;
        glGetQueryObjectui64v(q, GL_QUERY_RESULT, &ns);
        glDeleteQueries(1, &q);
    }
}

GpuTimer::~GpuTimer()
{
    if (m_depth > 0 && m_current >= 0 && m_queries)
        glEndQuery(GL_TIME_ELAPSED);
    for (QuerySet& s : m_ring)
        if (!s.queries.empty())
            glDeleteQueries(GLsizei(s.queries.size()), s.queries.data());
}

void GpuTimer::beginFrame()
{
    closeFrame();
    collect(false);
    m_frameOpen = true;
    ++m_frameCount;
    m_current = -1;
    for (int i = 0; i < kRingSize; ++i)
        if (m_ring[i].state == SetState::Free) {
            m_current = i;
            break;
        }
    if (m_current < 0)
        return; // the GPU is a whole ring behind: this frame goes untimed rather than waiting
    QuerySet& s = m_ring[m_current];
    s.state = SetState::Recording;
    s.timings = {};
    s.timings.frame = m_frameCount;
    s.timings.gpuQueries = m_queries;
    s.timings.finishedPasses = m_finishPasses;
    s.begun.clear();
    s.frameBegun = s.lastEnded = Clock::now();
}

void GpuTimer::begin(const char* name)
{
    if (!m_frameOpen)
        beginFrame();
    if (m_depth++ > 0 || m_current < 0)
        return;
    QuerySet& s = m_ring[m_current];
    if (m_finishPasses)
        glFinish(); // what came before is not this pass's
    const std::size_t i = s.timings.passes.size();
    if (m_queries) {
        if (i == s.queries.size()) {
            GLuint q = 0;
            glCreateQueries(GL_TIME_ELAPSED, 1, &q);
            s.queries.push_back(q);
        }
        glBeginQuery(GL_TIME_ELAPSED, s.queries[i]);
    }
    s.timings.passes.push_back(PassTiming{name, 0.0, 0.0});
    s.begun.push_back(Clock::now());
}

void GpuTimer::end()
{
    if (m_depth == 0 || --m_depth > 0 || m_current < 0)
        return;
    QuerySet& s = m_ring[m_current];
    if (m_queries)
        glEndQuery(GL_TIME_ELAPSED);
    if (m_finishPasses)
        glFinish();
    s.lastEnded = Clock::now();
    s.timings.passes.back().cpuMs = msBetween(s.begun.back(), s.lastEnded);
}

void GpuTimer::closeFrame()
{
    if (!m_frameOpen)
        return;
    m_frameOpen = false;
    if (m_depth > 0) { // a pass left open: closed here so that the next query may begin
        m_depth = 1;
        end();
    }
    if (m_current < 0)
        return;
    QuerySet& s = m_ring[m_current];
    m_current = -1;
    s.timings.cpuMs = msBetween(s.frameBegun, s.lastEnded);
    if (m_queries) {
        s.state = SetState::Waiting;
        return;
    }
    for (PassTiming& p : s.timings.passes) {
        p.gpuMs = p.cpuMs;
        p.gpuTimed = false;
        s.timings.gpuMs += p.gpuMs;
    }
    m_results = s.timings;
    s.state = SetState::Free;
}

void GpuTimer::collect(bool wait)
{
    for (;;) {
        QuerySet* oldest = nullptr;
        for (QuerySet& s : m_ring)
            if (s.state == SetState::Waiting && (!oldest || s.timings.frame < oldest->timings.frame))
                oldest = &s;
        if (!oldest)
            return;
        if (!wait)
            for (std::size_t i = 0; i < oldest->timings.passes.size(); ++i) {
                GLuint available = 0;
                glGetQueryObjectuiv(oldest->queries[i], GL_QUERY_RESULT_AVAILABLE, &available);
                if (!available)
                    return; // queries finish in order: the newer sets are not done either
            }
        read(*oldest);
        if (oldest->timings.frame > m_results.frame)
            m_results = oldest->timings;
        oldest->state = SetState::Free;
    }
}

void GpuTimer::read(QuerySet& set)
{
    const double sinceFrame = msBetween(set.frameBegun, Clock::now());
    set.timings.gpuMs = 0.0;
    for (std::size_t i = 0; i < set.timings.passes.size(); ++i) {
        PassTiming& p = set.timings.passes[i];
        GLuint64 ns = 0;
        glGetQueryObjectui64v(set.queries[i], GL_QUERY_RESULT, &ns);
        p.gpuMs = double(ns) / 1e6;
        // No pass takes longer than its whole frame has so far (5 ms allowed for the two
        // clocks). Mesa 22's llvmpipe answers some queries with a time since boot (seen on
        // passes that switch framebuffers while the query runs): the CPU time stands in there.
        if (!(p.gpuMs <= sinceFrame + 5.0)) {
            p.gpuMs = p.cpuMs;
            p.gpuTimed = false;
        }
        set.timings.gpuMs += p.gpuMs;
    }
}

void GpuTimer::finishFrame()
{
    closeFrame();
    collect(true);
}

} // namespace lucent::gl
