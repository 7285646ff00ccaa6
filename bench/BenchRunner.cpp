#include "BenchRunner.h"

#include "BenchRays.h"
#include "EmbreeBvhBuilder.h"
#include "EmbreeRayTracer.h"
#include "bvh/BvhStatistics.h"
#include "bvh/BvhTraversal.h"
#include "bvh/WideBvh.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <limits>
#include <memory>

namespace lucent {

namespace {

double elapsedMs(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// CPU time of the calling thread: a single-threaded ray loop measured by it does not count the
/// time other processes on a shared machine take from it.
double threadCpuMs()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

using Trace = std::function<void(const BvhRay&, BvhHit&)>;

/// Traces every ray once on this thread; returns the thread CPU milliseconds, hits in `hits`.
double traceAll(const std::vector<BvhRay>& rays, std::vector<BvhHit>& hits, const Trace& trace)
{
    hits.assign(rays.size(), BvhHit{});
    const double start = threadCpuMs();
    for (std::size_t i = 0; i < rays.size(); ++i)
        trace(rays[i], hits[i]);
    return threadCpuMs() - start;
}

std::size_t sameHitMiss(const std::vector<BvhHit>& a, const std::vector<BvhHit>& b)
{
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        same += a[i].hit() == b[i].hit();
    return same;
}

void fillStatistics(BenchRecord& r, const BvhStatistics& s)
{
    r.sah = s.sah;
    r.epo = s.epo;
    r.nodes = s.nodes;
    r.leaves = s.leaves;
    r.references = s.references;
    r.triangles = s.triangles;
    r.maxDepth = s.maxDepth;
    r.bytesPerTriangle = s.bytesPerTriangle;
}

/// One timed ray tracer: where its rays per second and its agreement go.
struct Tracer
{
    Trace trace;
    double* primaryMrays;
    double* diffuseMrays;
    double* agreement; ///< lowered to this tracer's agreement where that is lower
    double bestPrimaryMs = std::numeric_limits<double>::max();
    double bestDiffuseMs = std::numeric_limits<double>::max();
};

} // namespace

float BenchRunner::rayOffset(const BenchScene& scene)
{
    return 1e-5f * std::max(glm::length(scene.hi - scene.lo), 1e-6f);
}

std::vector<BenchRecord> BenchRunner::run(const BenchScene& scene) const
{
    const std::span<const BvhTriangle> tris(scene.triangles);
    const BvhBuildOptions& opt = settings_.options;
    const EmbreeBvhBuilder embreeBuilder(device_);
    std::fprintf(stderr, "%s: %zu triangles\n", scene.name.c_str(), tris.size());

    // Rows and how each builds its tree. Repetitions go round the builders (and below round the
    // tracers), so a busy moment on a shared machine does not fall on one row's every try.
    std::vector<BenchRecord> rows;
    std::vector<std::function<Bvh(double*)>> builds;
    for (BvhQuality q : {BvhQuality::Fast, BvhQuality::Medium, BvhQuality::High}) {
        rows.push_back({scene.name, q == BvhQuality::Fast     ? "lucent-fast"
                                    : q == BvhQuality::Medium ? "lucent-medium"
                                                              : "lucent-high"});
        builds.push_back([&, q](double* ms) {
            BvhBuildOptions o = opt;
            o.quality = q;
            const auto start = std::chrono::steady_clock::now();
            Bvh bvh = buildBvh(tris, o);
            *ms = elapsedMs(start);
            return bvh;
        });
    }
    for (RTCBuildQuality q : {RTC_BUILD_QUALITY_MEDIUM, RTC_BUILD_QUALITY_HIGH}) {
        rows.push_back({scene.name, q == RTC_BUILD_QUALITY_HIGH ? "embree-high" : "embree-medium"});
        const EmbreeBuildSettings es{q, opt.maxLeafTriangles, opt.traversalCost, opt.triangleCost, opt.splitBudget};
        builds.push_back([&, es](double* ms) { return embreeBuilder.build(tris, es, ms); });
    }
    std::vector<Bvh> trees(rows.size());
    std::vector<WideBvh> wideTrees(rows.size());
    for (BenchRecord& r : rows)
        r.buildMs = r.wideBuildMs = std::numeric_limits<double>::max();
    for (int rep = 0; rep < std::max(1, settings_.buildRepetitions); ++rep)
        for (std::size_t i = 0; i < rows.size(); ++i) {
            double ms = 0;
            trees[i] = builds[i](&ms);
            rows[i].buildMs = std::min(rows[i].buildMs, ms);
            const auto start = std::chrono::steady_clock::now();
            wideTrees[i] = buildWideBvh(trees[i], tris);
            rows[i].wideBuildMs = std::min(rows[i].wideBuildMs, elapsedMs(start));
        }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto start = std::chrono::steady_clock::now();
        fillStatistics(rows[i], BvhStatistics::compute(trees[i], tris, opt.traversalCost, opt.triangleCost));
        std::fprintf(stderr, "  %s: built in %.1f ms, statistics in %.0f ms\n", rows[i].builder.c_str(),
                     rows[i].buildMs, elapsedMs(start));
    }

    // Embree's own scenes, and the rays: the bounce rays start from rtcIntersect1's primary hits
    // on the HIGH scene (the reference), so every tracer traces the very same rays.
    const EmbreeRayTracer embreeMedium(device_, tris, RTC_BUILD_QUALITY_MEDIUM);
    const EmbreeRayTracer embreeHigh(device_, tris, RTC_BUILD_QUALITY_HIGH);
    BenchRecord& mediumRow = rows[3];
    BenchRecord& highRow = rows[4];
    mediumRow.commitMs = embreeMedium.commitMilliseconds();
    highRow.commitMs = embreeHigh.commitMilliseconds();
    auto embree = [](const EmbreeRayTracer& t) -> Trace { return [&t](const BvhRay& ray, BvhHit& hit) { t.intersect(ray, hit); }; };
    auto ours = [tris](const Bvh& bvh) -> Trace {
        return [&bvh, tris](const BvhRay& ray, BvhHit& hit) { intersectClosest(bvh, tris, ray, hit); };
    };
    auto oursWide = [](const WideBvh& bvh) -> Trace {
        return [&bvh](const BvhRay& ray, BvhHit& hit) { intersectClosest(bvh, ray, hit); };
    };
    const std::vector<BvhRay> primary = BenchRays::primary(scene.lo, scene.hi, settings_.side);
    std::vector<BvhHit> refPrimary, refDiffuse, hits;
    traceAll(primary, refPrimary, embree(embreeHigh));
    const std::vector<BvhRay> diffuse = BenchRays::diffuse(primary, refPrimary, tris, rayOffset(scene), settings_.seed);
    traceAll(diffuse, refDiffuse, embree(embreeHigh));

    std::vector<Tracer> tracers;
    for (std::size_t i = 0; i < 3; ++i) {
        tracers.push_back({ours(trees[i]), &rows[i].binaryPrimaryMrays, &rows[i].binaryDiffuseMrays, &rows[i].agreement});
        tracers.push_back({oursWide(wideTrees[i]), &rows[i].widePrimaryMrays, &rows[i].wideDiffuseMrays, &rows[i].agreement});
    }
    tracers.push_back({embree(embreeMedium), &mediumRow.primaryMrays, &mediumRow.diffuseMrays, &mediumRow.agreement});
    tracers.push_back({embree(embreeHigh), &highRow.primaryMrays, &highRow.diffuseMrays, &highRow.agreement});
    for (std::size_t i = 3; i < 5; ++i) {
        tracers.push_back({ours(trees[i]), &rows[i].treePrimaryMrays, &rows[i].treeDiffuseMrays, &rows[i].agreement});
        tracers.push_back({oursWide(wideTrees[i]), &rows[i].treeWidePrimaryMrays, &rows[i].treeWideDiffuseMrays,
                           &rows[i].agreement});
    }
    for (BenchRecord& r : rows)
        r.agreement = 1.0;
    const double totalRays = double(primary.size() + diffuse.size());
    for (int rep = 0; rep < std::max(1, settings_.rayRepetitions); ++rep)
        for (Tracer& t : tracers) {
            t.bestPrimaryMs = std::min(t.bestPrimaryMs, traceAll(primary, hits, t.trace));
            std::size_t same = sameHitMiss(hits, refPrimary);
            t.bestDiffuseMs = std::min(t.bestDiffuseMs, traceAll(diffuse, hits, t.trace));
            same += sameHitMiss(hits, refDiffuse);
            if (rep == 0 && totalRays > 0)
                *t.agreement = std::min(*t.agreement, double(same) / totalRays);
        }
    for (const Tracer& t : tracers) {
        *t.primaryMrays = primary.empty() ? 0.0 : double(primary.size()) / (t.bestPrimaryMs * 1e3);
        *t.diffuseMrays = diffuse.empty() ? 0.0 : double(diffuse.size()) / (t.bestDiffuseMs * 1e3);
    }
    // Our rows report the layout that traces both ray sets in less time.
    auto seconds = [&](double primaryMrays, double diffuseMrays) {
        return (primaryMrays > 0 ? double(primary.size()) / primaryMrays : 0.0) +
               (diffuseMrays > 0 ? double(diffuse.size()) / diffuseMrays : 0.0);
    };
    for (std::size_t i = 0; i < 3; ++i) {
        BenchRecord& r = rows[i];
        const bool wide = seconds(r.widePrimaryMrays, r.wideDiffuseMrays) <= seconds(r.binaryPrimaryMrays, r.binaryDiffuseMrays);
        r.layout = wide ? "wide" : "binary";
        r.primaryMrays = wide ? r.widePrimaryMrays : r.binaryPrimaryMrays;
        r.diffuseMrays = wide ? r.wideDiffuseMrays : r.binaryDiffuseMrays;
    }
    return rows;
}

} // namespace lucent
