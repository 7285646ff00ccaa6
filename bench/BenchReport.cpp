#include "BenchReport.h"

#include <cstdio>
#include <map>

namespace lucent {

namespace {

std::string format(const char* fmt, auto... args)
{
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, args...);
    return buf;
}

/// JSON string body: quotes, backslashes and control characters escaped.
std::string escaped(const std::string& s)
{
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\')
            out += {'\\', c};
        else if (static_cast<unsigned char>(c) < 0x20)
            out += format("\\u%04x", unsigned(c));
        else
            out += c;
    }
    return out;
}

const BenchRecord* find(const std::vector<BenchRecord>& rows, const std::string& scene, const char* builder)
{
    for (const BenchRecord& r : rows)
        if (r.scene == scene && r.builder == builder)
            return &r;
    return nullptr;
}

} // namespace

std::string BenchReport::table(const std::vector<BenchRecord>& rows)
{
    std::string out = format("%-28s %-14s %10s %8s %8s %9s %9s %6s %5s %9s %9s %8s %6s %9s %9s %8s\n", "scene",
                             "builder", "build ms", "SAH", "EPO", "nodes", "refs", "B/tri", "depth", "prim Mr/s",
                             "diff Mr/s", "agree", "layout", "bin prim", "bin diff", "wide ms");
    for (const BenchRecord& r : rows) {
        const bool ours = !r.layout.empty();
        out += format("%-28s %-14s %10.1f %8.2f %8.3f %9zu %9zu %6.1f %5u %9.3f %9.3f %7.3f%% %6s %9.3f %9.3f %8.1f\n",
                      r.scene.c_str(), r.builder.c_str(), r.buildMs, r.sah, r.epo, r.nodes, r.references,
                      r.bytesPerTriangle, r.maxDepth, r.primaryMrays, r.diffuseMrays, 100.0 * r.agreement,
                      ours ? r.layout.c_str() : "-", ours ? r.binaryPrimaryMrays : r.treePrimaryMrays,
                      ours ? r.binaryDiffuseMrays : r.treeDiffuseMrays, r.wideBuildMs);
    }
    return out + "(layout: ours in the faster of binary and wide, the prim/diff columns; bin prim/diff: the binary "
                 "layout, for embree rows our binary traversal on Embree's tree; wide ms: buildWideBvh)\n";
}

std::string BenchReport::ratios(const std::vector<BenchRecord>& rows)
{
    std::string out;
    std::map<std::string, bool> seen;
    for (const BenchRecord& row : rows) {
        if (seen[row.scene])
            continue;
        seen[row.scene] = true;
        const BenchRecord* ours = find(rows, row.scene, "lucent-high");
        const BenchRecord* theirs = find(rows, row.scene, "embree-high");
        if (!ours || !theirs)
            continue;
        out += format("%s: lucent-high (%s) / embree-high: build time %.2fx (goal <= 1), primary rays/s %.2fx, diffuse "
                      "rays/s %.2fx (goals >= 1); SAH %.3fx, EPO %.3fx\n",
                      row.scene.c_str(), ours->layout.c_str(), ours->buildMs / theirs->buildMs,
                      ours->primaryMrays / theirs->primaryMrays,
                      ours->diffuseMrays / theirs->diffuseMrays, ours->sah / theirs->sah,
                      theirs->epo > 0 ? ours->epo / theirs->epo : 0.0);
        out += format("%s:   our traversal on embree-high's tree: %.3f / %.3f Mrays/s primary / diffuse (%.2fx / "
                      "%.2fx rtcIntersect1); Embree's own HIGH scene commit (its wide BVH) %.1f ms, lucent-high "
                      "build %.2fx that\n",
                      row.scene.c_str(), theirs->treePrimaryMrays, theirs->treeDiffuseMrays,
                      theirs->treePrimaryMrays / theirs->primaryMrays, theirs->treeDiffuseMrays / theirs->diffuseMrays,
                      theirs->commitMs, ours->buildMs / theirs->commitMs);
        out += format("%s:   lucent-high binary / wide: %.3f / %.3f Mrays/s primary, %.3f / %.3f diffuse; our wide "
                      "traversal on embree-high's tree %.3f / %.3f (%.2fx / %.2fx rtcIntersect1)\n",
                      row.scene.c_str(), ours->binaryPrimaryMrays, ours->widePrimaryMrays, ours->binaryDiffuseMrays,
                      ours->wideDiffuseMrays, theirs->treeWidePrimaryMrays, theirs->treeWideDiffuseMrays,
                      theirs->treeWidePrimaryMrays / theirs->primaryMrays,
                      theirs->treeWideDiffuseMrays / theirs->diffuseMrays);
    }
    return out;
}

std::string BenchReport::json(const std::vector<BenchRecord>& rows)
{
    std::string out = "[\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const BenchRecord& r = rows[i];
        out += format("  {\"scene\": \"%s\", \"builder\": \"%s\", \"build_ms\": %.4f, \"sah\": %.6f, \"epo\": %.6f, "
                      "\"nodes\": %zu, \"bytes_per_triangle\": %.4f, \"primary_mrays\": %.6f, \"diffuse_mrays\": %.6f, ",
                      escaped(r.scene).c_str(), r.builder.c_str(), r.buildMs, r.sah, r.epo, r.nodes, r.bytesPerTriangle,
                      r.primaryMrays, r.diffuseMrays);
        out += format("\"leaves\": %zu, \"references\": %zu, \"triangles\": %zu, \"max_depth\": %u, \"agreement\": %.6f, "
                      "\"wide_build_ms\": %.4f",
                      r.leaves, r.references, r.triangles, r.maxDepth, r.agreement, r.wideBuildMs);
        if (!r.layout.empty())
            out += format(", \"layout\": \"%s\", \"binary_primary_mrays\": %.6f, \"binary_diffuse_mrays\": %.6f, "
                          "\"wide_primary_mrays\": %.6f, \"wide_diffuse_mrays\": %.6f",
                          r.layout.c_str(), r.binaryPrimaryMrays, r.binaryDiffuseMrays, r.widePrimaryMrays,
                          r.wideDiffuseMrays);
        if (r.builder.rfind("embree", 0) == 0)
            out += format(", \"lucent_traversal_primary_mrays\": %.6f, \"lucent_traversal_diffuse_mrays\": %.6f, "
                          "\"lucent_wide_traversal_primary_mrays\": %.6f, \"lucent_wide_traversal_diffuse_mrays\": %.6f, "
                          "\"scene_commit_ms\": %.4f",
                          r.treePrimaryMrays, r.treeDiffuseMrays, r.treeWidePrimaryMrays, r.treeWideDiffuseMrays,
                          r.commitMs);
        out += i + 1 < rows.size() ? "},\n" : "}\n";
    }
    return out + "]\n";
}

} // namespace lucent
