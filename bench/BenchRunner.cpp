#include "BenchRunner.h"

#include "BenchRays.h"
#include "EmbreeBvhBuilder.h"
#include "EmbreeRayTracer.h"
#include "bvh/BvhStatistics.h"
#include "bvh/BvhTraversal.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

namespace lucent {

namespace {

double elapsedMs(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// Traces every ray on this thread, best of `repetitions`; returns million rays per second and
/// leaves the hits in `hits`.
template <class Trace>
double bestMrays(const std::vector<BvhRay>& rays, std::vector<BvhHit>& hits, int repetitions, Trace trace)
{
    hits.assign(rays.size(), BvhHit{});
    double best = std::numeric_limits<double>::max();
    for (int r = 0; r < repetitions; ++r) {
        std::fill(hits.begin(), hits.end(), BvhHit{});
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < rays.size(); ++i)
            trace(rays[i], hits[i]);
        best = std::min(best, elapsedMs(start));
    }
    return rays.empty() ? 0.0 : double(rays.size()) / (best * 1e3);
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

/// BvhStatistics::compute, its time on stderr (EPO clips triangles to boxes: seconds, not ms).
BvhStatistics statistics(const Bvh& bvh, std::span<const BvhTriangle> tris, float ct, float ci)
{
    const auto start = std::chrono::steady_clock::now();
    BvhStatistics s = BvhStatistics::compute(bvh, tris, ct, ci);
    std::fprintf(stderr, "  statistics in %.0f ms\n", elapsedMs(start));
    return s;
}

const char* qualityName(BvhQuality q)
{
    return q == BvhQuality::Fast ? "fast" : q == BvhQuality::Medium ? "medium" : "high";
}

} // namespace

float BenchRunner::rayOffset(const BenchScene& scene)
{
    return 1e-5f * std::max(glm::length(scene.hi - scene.lo), 1e-6f);
}

std::vector<BenchRecord> BenchRunner::run(const BenchScene& scene) const
{
    const std::span<const BvhTriangle> tris(scene.triangles);
    const int reps = std::max(1, settings_.rayRepetitions);
    const BvhBuildOptions& opt = settings_.options;

    // The reference and the ray sets: rtcIntersect1 on Embree's HIGH scene; the bounce rays
    // start from its primary hits, so every tracer traces the very same rays.
    std::fprintf(stderr, "%s: %zu triangles; Embree reference scene\n", scene.name.c_str(), tris.size());
    const EmbreeRayTracer reference(device_, tris, RTC_BUILD_QUALITY_HIGH);
    const std::vector<BvhRay> primary = BenchRays::primary(scene.lo, scene.hi, settings_.side);
    std::vector<BvhHit> refPrimary, refDiffuse, hits;
    auto embreeTrace = [](const EmbreeRayTracer& t) { return [&t](const BvhRay& ray, BvhHit& hit) { t.intersect(ray, hit); }; };
    const double refPrimaryMrays = bestMrays(primary, refPrimary, reps, embreeTrace(reference));
    const std::vector<BvhRay> diffuse = BenchRays::diffuse(primary, refPrimary, tris, rayOffset(scene), settings_.seed);
    const double refDiffuseMrays = bestMrays(diffuse, refDiffuse, reps, embreeTrace(reference));
    const double totalRays = double(primary.size() + diffuse.size());

    // Times both ray sets through `trace` and returns the hit/miss agreement with the reference.
    auto measure = [&](auto trace, double* primaryMrays, double* diffuseMrays) {
        *primaryMrays = bestMrays(primary, hits, reps, trace);
        std::size_t same = sameHitMiss(hits, refPrimary);
        *diffuseMrays = bestMrays(diffuse, hits, reps, trace);
        same += sameHitMiss(hits, refDiffuse);
        return totalRays > 0 ? double(same) / totalRays : 1.0;
    };
    auto ourTrace = [&](const Bvh& bvh) {
        return [&bvh, tris](const BvhRay& ray, BvhHit& hit) { intersectClosest(bvh, tris, ray, hit); };
    };

    std::vector<BenchRecord> rows;
    for (BvhQuality q : {BvhQuality::Fast, BvhQuality::Medium, BvhQuality::High}) {
        BenchRecord r{scene.name, std::string("lucent-") + qualityName(q)};
        std::fprintf(stderr, "%s: %s\n", scene.name.c_str(), r.builder.c_str());
        BvhBuildOptions o = opt;
        o.quality = q;
        Bvh bvh;
        r.buildMs = std::numeric_limits<double>::max();
        for (int b = 0; b < std::max(1, settings_.buildRepetitions); ++b) {
            const auto start = std::chrono::steady_clock::now();
            bvh = buildBvh(tris, o);
            r.buildMs = std::min(r.buildMs, elapsedMs(start));
        }
        fillStatistics(r, statistics(bvh, tris, o.traversalCost, o.triangleCost));
        r.agreement = measure(ourTrace(bvh), &r.primaryMrays, &r.diffuseMrays);
        rows.push_back(r);
    }

    const EmbreeBvhBuilder builder(device_);
    for (RTCBuildQuality q : {RTC_BUILD_QUALITY_MEDIUM, RTC_BUILD_QUALITY_HIGH}) {
        const bool high = q == RTC_BUILD_QUALITY_HIGH;
        BenchRecord r{scene.name, high ? "embree-high" : "embree-medium"};
        std::fprintf(stderr, "%s: %s\n", scene.name.c_str(), r.builder.c_str());
        const EmbreeBuildSettings es{q, opt.maxLeafTriangles, opt.traversalCost, opt.triangleCost, opt.splitBudget};
        Bvh bvh;
        r.buildMs = std::numeric_limits<double>::max();
        for (int b = 0; b < std::max(1, settings_.buildRepetitions); ++b) {
            double ms = 0;
            bvh = builder.build(tris, es, &ms);
            r.buildMs = std::min(r.buildMs, ms);
        }
        fillStatistics(r, statistics(bvh, tris, opt.traversalCost, opt.triangleCost));
        const double treeAgreement = measure(ourTrace(bvh), &r.treePrimaryMrays, &r.treeDiffuseMrays);
        if (high) {
            r.primaryMrays = refPrimaryMrays;
            r.diffuseMrays = refDiffuseMrays;
            r.commitMs = reference.commitMilliseconds();
            r.agreement = treeAgreement;
        } else {
            const EmbreeRayTracer tracer(device_, tris, q);
            r.commitMs = tracer.commitMilliseconds();
            r.agreement = std::min(treeAgreement, measure(embreeTrace(tracer), &r.primaryMrays, &r.diffuseMrays));
        }
        rows.push_back(r);
    }
    return rows;
}

} // namespace lucent
