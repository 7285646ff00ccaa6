#include "BvhBuilder.h"

#include "BinnedSahBuilder.h"
#include "BvhBuildTree.h"
#include "BvhReinsertionOptimizer.h"
#include "SweepSahBuilder.h"
#include "TrianglePreSplitter.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <thread>

namespace lucent {

namespace {
bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
bool finite(const BvhTriangle& t) { return finite(t.v0) && finite(t.v1) && finite(t.v2); }

BvhReference referenceOf(const BvhTriangle& t, std::uint32_t index)
{
    return {glm::min(glm::min(t.v0, t.v1), t.v2), index, glm::max(glm::max(t.v0, t.v1), t.v2)};
}
} // namespace

Bvh buildBvh(std::span<const BvhTriangle> triangles, const BvhBuildOptions& options, BvhBuildReport* report)
{
    const auto start = std::chrono::steady_clock::now();
    BvhBuildOptions o = options;
    o.maxLeafTriangles = std::max<std::uint32_t>(o.maxLeafTriangles, 1);
    const int threads = o.threads > 0 ? o.threads : std::max(1, int(std::thread::hardware_concurrency()));

    std::vector<std::uint32_t> valid;
    valid.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i)
        if (finite(triangles[i]))
            valid.push_back(std::uint32_t(i));

    std::vector<BvhReference> refs;
    const bool presplit = o.quality == BvhQuality::High && o.allowSplits && o.splitBudget > 0.0f;
    if (presplit) {
        refs = TrianglePreSplitter(triangles, valid, o.splitBudget).references();
    } else {
        refs.reserve(valid.size());
        for (std::uint32_t i : valid)
            refs.push_back(referenceOf(triangles[i], i));
    }

    Bvh bvh;
    if (refs.empty()) {
        bvh.nodes.resize(2);
        bvh.nodes[0].min = glm::vec3(FLT_MAX);
        bvh.nodes[0].max = glm::vec3(-FLT_MAX);
    } else {
        BvhBuildTree tree(refs.size());
        std::vector<std::uint32_t> triangleAt;
        if (o.quality == BvhQuality::Fast)
            triangleAt = BinnedSahBuilder(refs, o, threads, tree).build();
        else
            triangleAt = SweepSahBuilder(refs, o, threads, tree).build();
        bvh = tree.compact(triangleAt);
        if (o.quality == BvhQuality::High && o.reinsertion) {
            BvhReinsertionReport r;
            bvh = optimizeByReinsertion(bvh, {}, &r);
            if (report) {
                report->interiorAreaBeforeReinsertion = r.interiorAreaBefore;
                report->interiorAreaAfterReinsertion = r.interiorAreaAfter;
            }
        }
    }

    if (report) {
        report->inputTriangles = triangles.size();
        report->excludedTriangles = triangles.size() - valid.size();
        report->references = refs.size();
        report->buildMilliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    return bvh;
}

} // namespace lucent
