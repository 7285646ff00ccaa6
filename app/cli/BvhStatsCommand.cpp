#include "BvhStatsCommand.h"

#include "SceneArgument.h"
#include "bvh/BvhStatistics.h"
#include "bvh/SceneBvh.h"
#include "document/RenderSceneBuilder.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace lucent {
namespace {

int usageError(const char* message)
{
    std::fprintf(stderr, "lucent bench: %s\nusage: lucent bench bvh [SCENE] [--quality fast|medium|high] [--json]\n",
                 message);
    return 2;
}

QJsonObject toJson(const BvhStatistics& s, bool withEpo)
{
    QJsonObject o{{"sah", s.sah},
                  {"sahInterior", s.sahInterior},
                  {"sahLeaves", s.sahLeaves},
                  {"traversalCost", double(s.traversalCost)},
                  {"triangleCost", double(s.triangleCost)},
                  {"nodes", qint64(s.nodes)},
                  {"leaves", qint64(s.leaves)},
                  {"references", qint64(s.references)},
                  {"maxDepth", int(s.maxDepth)},
                  {"traversalStack", int(s.traversalStack)},
                  {"bytesPerTriangle", s.bytesPerTriangle},
                  {"meanLeafSize", s.meanLeafSize},
                  {"maxLeafSize", int(s.maxLeafSize)}};
    if (withEpo)
        o["epo"] = s.epo;
    return o;
}

} // namespace

int runBvhStatsCommand(const std::vector<std::string>& args)
{
    std::string path;
    bool json = false;
    BvhQuality quality = BvhQuality::High;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--json") {
            json = true;
        } else if (a == "--quality") {
            const std::string q = i + 1 < args.size() ? args[++i] : std::string();
            if (q == "fast")
                quality = BvhQuality::Fast;
            else if (q == "medium")
                quality = BvhQuality::Medium;
            else if (q == "high")
                quality = BvhQuality::High;
            else
                return usageError("--quality needs fast, medium or high");
        } else if (!a.empty() && a[0] == '-') {
            return usageError(("unknown option " + a).c_str());
        } else if (path.empty()) {
            path = a;
        } else {
            return usageError("more than one scene given");
        }
    }
    Scene scene;
    if (!loadSceneArgument(path, &scene))
        return 1;
    const RenderScene rs = RenderSceneBuilder::build(scene);
    SceneBvh bvh(SceneBvhOptions{quality});
    const SceneBvhReport report = bvh.build(rs);

    // Per BLAS, largest first, with the build time SceneBvh recorded.
    struct Row
    {
        std::uint32_t mesh;
        std::size_t instances;
        bool refittable;
        double ms;
        BvhStatistics stats;
    };
    std::vector<Row> rows;
    for (std::uint32_t m = 0; m < bvh.blases().size(); ++m) {
        const SceneBlas& blas = bvh.blases()[m];
        if (!blas.built)
            continue;
        const std::size_t uses = std::size_t(std::count_if(rs.instances.begin(), rs.instances.end(),
                                                           [&](const RenderInstance& in) { return in.mesh == m; }));
        rows.push_back({m, uses, blas.refittable, blas.buildMilliseconds,
                        BvhStatistics::compute(blas.bvh, blas.triangles, 1.0f, 1.0f)});
    }
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
        return a.stats.triangles != b.stats.triangles ? a.stats.triangles > b.stats.triangles : a.mesh < b.mesh;
    });
    // The TLAS's leaves are instance boxes: each stands in as a degenerate triangle across its
    // box's diagonal, whose box is the instance's, so the SAH is exact; EPO means nothing there.
    std::vector<BvhTriangle> boxes;
    for (std::uint32_t instance : bvh.tlasInstances()) {
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        rs.extendByInstance(rs.instances[instance], lo, hi);
        boxes.push_back({lo, hi, lo});
    }
    const BvhStatistics tlas = boxes.empty() ? BvhStatistics{} : BvhStatistics::compute(bvh.tlas(), boxes, 1.0f, 1.0f);

    std::size_t triangles = 0, bytes = 0;
    for (const Row& r : rows) {
        triangles += r.stats.triangles;
        bytes += std::size_t(r.stats.bytesPerTriangle * double(r.stats.triangles) + 0.5);
    }
    const std::string name = path.empty() ? std::string("(built-in scene)") : std::filesystem::path(path).filename().string();
    const char* qualityName = quality == BvhQuality::Fast ? "fast" : quality == BvhQuality::Medium ? "medium" : "high";
    if (json) {
        QJsonArray blasArray;
        for (const Row& r : rows) {
            QJsonObject o = toJson(r.stats, true);
            o["mesh"] = int(r.mesh);
            o["instances"] = qint64(r.instances);
            o["triangles"] = qint64(r.stats.triangles);
            o["refittable"] = r.refittable;
            o["buildMs"] = r.ms;
            blasArray.append(o);
        }
        QJsonObject t = toJson(tlas, false);
        t["instances"] = qint64(report.tlasInstances);
        t["buildMs"] = report.tlasMilliseconds;
        QJsonObject out{{"scene", QString::fromStdString(name)},
                        {"quality", qualityName},
                        {"blasCount", qint64(rows.size())},
                        {"blasTriangles", qint64(triangles)},
                        {"blasBytes", qint64(bytes)},
                        {"blasBuildMs", report.blasMilliseconds},
                        {"blas", blasArray},
                        {"tlas", t}};
        std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Compact).constData());
        return 0;
    }
    std::printf("scene       %s, quality %s\n", name.c_str(), qualityName);
    std::printf("BLAS        %zu (one per mesh in use; %zu triangles, %.1f MiB, built in %.1f ms on all cores)\n",
                rows.size(), triangles, double(bytes) / (1024.0 * 1024.0), report.blasMilliseconds);
    std::printf("TLAS        %zu instances, built in %.2f ms, SAH %.3f, nodes %zu, depth %u\n", report.tlasInstances,
                report.tlasMilliseconds, tlas.sah, tlas.nodes, tlas.maxDepth);
    std::printf("\n%6s %9s %5s %9s %8s %7s %8s %6s %6s %6s %8s\n", "mesh", "triangles", "inst", "build ms", "SAH",
                "EPO", "nodes", "depth", "stack", "B/tri", "refit");
    const std::size_t shown = std::min<std::size_t>(rows.size(), 12);
    for (std::size_t i = 0; i < shown; ++i) {
        const Row& r = rows[i];
        std::printf("%6u %9zu %5zu %9.2f %8.3f %7.3f %8zu %6u %6u %6.1f %8s\n", r.mesh, r.stats.triangles, r.instances,
                    r.ms, r.stats.sah, r.stats.epo, r.stats.nodes, r.stats.maxDepth, r.stats.traversalStack,
                    r.stats.bytesPerTriangle, r.refittable ? "yes" : "no");
    }
    if (rows.size() > shown)
        std::printf("(%zu smaller BLASes not shown; --json lists all)\n", rows.size() - shown);
    if (!rows.empty())
        std::printf("\nLargest BLAS in full:\n%s\n", rows.front().stats.describe().c_str());
    return 0;
}

} // namespace lucent
