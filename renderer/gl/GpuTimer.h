#pragma once
// Times the named passes of a frame on the GPU (GL_TIME_ELAPSED queries, one per pass) and on the
// CPU (a steady clock around the same calls). The editor never waits for the GPU: each frame's
// queries go into one set of a small ring and are read a frame or more later, once
// GL_QUERY_RESULT_AVAILABLE says they are done; a benchmark calls finishFrame() to wait for the
// frame it just drew. Where the context has no timer queries (GL_QUERY_COUNTER_BITS 0), the CPU
// time stands in for the GPU's and FrameTimings::gpuQueries says so.
//
// On llvmpipe a query times the calling thread: compute dispatches run there and are timed in
// full, but draws are binned there and rasterized by worker threads when something flushes
// them, so a draw still binned when its query ends reads far less than it costs (measured: a
// lone 1024x1024 full-screen draw 3-15 ms by query, 0.6-1.4 s run to its end; the renderer's
// passes flush inside themselves and read within a few percent of their finished times). With
// setFinishPasses(true) each pass is run to its end (glFinish) before its CPU clock stops,
// which makes the CPU time the pass's whole cost whatever the driver.

#include <glad/gl.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace lucent {

struct PassTiming
{
    std::string name;
    double gpuMs = 0.0; ///< GL_TIME_ELAPSED of the pass (the CPU time where there are no queries)
    double cpuMs = 0.0; ///< wall time of its calls (with finished passes: of the pass run to its end)
    /// false: gpuMs is cpuMs, as there are no timer queries or the driver's answer was impossible
    bool gpuTimed = true;
};

struct FrameTimings
{
    std::vector<PassTiming> passes; ///< in the order they ran
    double gpuMs = 0.0;             ///< the passes' GPU times summed
    double cpuMs = 0.0;             ///< wall time from beginFrame() to the frame's last pass ended
    bool gpuQueries = false;        ///< false: every gpuMs is the CPU clock's (no timer queries)
    bool finishedPasses = false;    ///< each pass was run to its end before its CPU clock stopped
    std::uint64_t frame = 0;        ///< 1 for the first frame begun, ...; 0: no frame has come back yet
};

namespace gl {

class GpuTimer
{
public:
    /// Needs a current GL context. `useQueries` false times on the CPU only (as a context
    /// without timer queries does).
    explicit GpuTimer(bool useQueries = true);
    ~GpuTimer();
    GpuTimer(const GpuTimer&) = delete;
    GpuTimer& operator=(const GpuTimer&) = delete;

    bool hasQueries() const { return m_queries; }
    /// Run each pass to its end (glFinish before and after it): for benchmarks, never the editor.
    void setFinishPasses(bool on) { m_finishPasses = on; }
    bool finishPasses() const { return m_finishPasses; }

    /// Closes the frame in progress (its queries wait in the ring) and starts the next; reads
    /// every waiting frame whose queries have come back, without waiting, and reports the newest.
    /// A frame begun while the whole ring is waiting is not timed.
    void beginFrame();
    /// Times one pass of the current frame (begun implicitly when none is). A pass begun inside
    /// another is counted in the outer one (time-elapsed queries do not nest).
    void begin(const char* name);
    void end();
    /// Closes the current frame and waits for its queries: results() is then that frame.
    void finishFrame();

    /// The newest frame whose times have come back (frame == 0 before the first).
    const FrameTimings& results() const { return m_results; }

    /// begin() in the constructor, end() in the destructor.
    class Scope
    {
    public:
        Scope(GpuTimer& timer, const char* name) : m_timer(timer) { m_timer.begin(name); }
        ~Scope() { m_timer.end(); }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        GpuTimer& m_timer;
    };

private:
    using Clock = std::chrono::steady_clock;
    enum class SetState { Free, Recording, Waiting };
    struct QuerySet
    {
        SetState state = SetState::Free;
        std::vector<GLuint> queries; ///< grown as a frame needs more; one per pass
        std::vector<Clock::time_point> begun; ///< when each pass's query began
        FrameTimings timings;
        Clock::time_point frameBegun;
        Clock::time_point lastEnded;
    };

    void closeFrame();
    /// Reads the waiting sets, oldest first; with `wait` blocks on each.
    void collect(bool wait);
    /// Reads one set's queries into its timings (the CPU time where a result cannot be true).
    void read(QuerySet& set);

    static constexpr int kRingSize = 4;
    bool m_queries = false;
    bool m_finishPasses = false;
    QuerySet m_ring[kRingSize];
    int m_current = -1;   ///< the set being recorded, -1: none
    int m_depth = 0;      ///< open begin() calls
    bool m_frameOpen = false;
    std::uint64_t m_frameCount = 0;
    FrameTimings m_results;
};

} // namespace gl
} // namespace lucent
