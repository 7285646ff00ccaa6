#include "BenchCommand.h"

#include "BvhStatsCommand.h"
#include "FrameBenchCommand.h"
#include "QualityBenchCommand.h"
#include "RasterBenchCommand.h"
#include "SceneArgument.h"
#include "StabilityCommand.h"
#include "document/DefaultScene.h"
#include "document/RenderSceneBuilder.h"
#include "io/SceneImporter.h"

#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

namespace lucent {

namespace {

/// A field of /proc/self/status ("VmRSS", "VmHWM") in bytes; -1 where there is none.
long long procStatusBytes(const char* field)
{
    std::ifstream in("/proc/self/status");
    const std::string key = std::string(field) + ":";
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0)
            return std::atoll(line.c_str() + key.size()) * 1024; // "VmHWM:   123456 kB"
    return -1;
}

template <class T>
std::size_t bytesOf(const std::vector<T>& v) { return v.size() * sizeof(T); }

/// What the loaded scene holds, by kind: the data a load must produce at the least.
struct DecodedSize
{
    std::size_t geometry = 0;  ///< vertex attributes, morph targets and indices
    std::size_t animation = 0; ///< key times and values, inverse bind matrices
    std::size_t pixels = 0;    ///< decoded RGBA8 images
    std::size_t encoded = 0;   ///< image file bytes, kept for saving them unchanged
    int images = 0, imagesDecoded = 0;
    std::size_t total() const { return geometry + animation + pixels + encoded; }
};

DecodedSize decodedSize(const Scene& scene)
{
    DecodedSize s;
    for (const Mesh& m : scene.meshes)
        for (const Primitive& p : m.primitives) {
            s.geometry += bytesOf(p.positions) + bytesOf(p.normals) + bytesOf(p.texcoords0) + bytesOf(p.texcoords1) +
                          bytesOf(p.colors0) + bytesOf(p.tangents) + bytesOf(p.joints0) + bytesOf(p.weights0) +
                          bytesOf(p.joints1) + bytesOf(p.weights1) + bytesOf(p.indices);
            for (const MorphTarget& t : p.targets)
                s.geometry += bytesOf(t.positions) + bytesOf(t.normals);
        }
    for (const Animation& a : scene.animations)
        for (const AnimationSampler& as : a.samplers)
            s.animation += bytesOf(as.times) + bytesOf(as.values);
    for (const Skin& skin : scene.skins)
        s.animation += bytesOf(skin.inverseBindMatrices);
    // Images may share their buffers: each buffer counts once.
    std::set<const void*> seen;
    for (const Image& img : scene.images) {
        ++s.images;
        s.imagesDecoded += img.pixels ? 1 : 0;
        if (img.pixels && seen.insert(img.pixels.get()).second)
            s.pixels += img.pixels->rgba.size();
        if (img.encoded && seen.insert(img.encoded.get()).second)
            s.encoded += img.encoded->size();
    }
    return s;
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

double msSince(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

double mib(long long bytes) { return double(bytes) / (1024.0 * 1024.0); }

int usageError(const char* message)
{
    std::fprintf(stderr, "lucent bench: %s\nusage: lucent bench load [SCENE] [--repeat N] [--json]\n"
                         "       lucent bench bvh [SCENE] [--quality fast|medium|high] [--json]\n"
                         "       lucent bench raster [SCENE] [--width W --height H] [--frames N] [--json]\n"
                         "       lucent bench frame [SCENE] [--size WxH] [--frames N] [--warmup N] [--vxgi] [--bloom]\n"
                         "                          [--shadows on|off] [--json FILE]\n"
                         "       lucent bench quality [SCENE...] [--json FILE] [--quick] (see lucent --help)\n"
                         "       lucent bench stability [--case ID...] [--markdown FILE] [--json FILE] [--list]\n", message);
    return 2;
}

} // namespace

int runBenchCommand(const std::vector<std::string>& args)
{
    if (!args.empty() && args[0] == "bvh")
        return runBvhStatsCommand(args);
    if (!args.empty() && args[0] == "raster")
        return runRasterBenchCommand(args);
    if (!args.empty() && args[0] == "frame")
        return runFrameBenchCommand(args);
    if (!args.empty() && args[0] == "quality")
        return runQualityBenchCommand(args);
    if (!args.empty() && args[0] == "stability")
        return runStabilityCommand(args);
    if (args.empty() || args[0] != "load")
        return usageError("the benchmarks are `load`, `bvh`, `raster`, `frame`, `quality` and `stability`");
    std::string path;
    int repeat = 1;
    bool json = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--repeat") {
            if (i + 1 >= args.size() || !parsePositive(args[++i], &repeat))
                return usageError("--repeat needs a positive integer");
        } else if (a == "--json") {
            json = true;
        } else if (!a.empty() && a[0] == '-') {
            return usageError(("unknown option " + a).c_str());
        } else if (path.empty()) {
            path = a;
        } else {
            return usageError("more than one scene given");
        }
    }

    // Each repeat is a whole load: the file imported (images decoded, as the editor has them
    // before the first frame) and the renderer's input built from it; both are freed before
    // the next. The peak is read after the first, so it is that of a load in a fresh process.
    const long long rssBefore = procStatusBytes("VmRSS");
    const long long rssBeforeFiles = procStatusBytes("RssFile"); // mapped libraries, mostly
    long long peakFirst = -1, rssLoaded = -1;
    std::vector<double> importMs, buildMs, totalMs;
    DecodedSize size;
    std::size_t renderBytes = 0, triangles = 0;
    for (int i = 0; i < repeat; ++i) {
        const auto start = std::chrono::steady_clock::now();
        ImportResult r;
        if (path.empty()) {
            r.ok = true;
            r.scene = makeDefaultScene();
        } else {
            r = SceneImporter::load(path);
        }
        if (!r.ok) {
            std::fprintf(stderr, "lucent: error: %s\n", r.error.c_str());
            return 1;
        }
        importMs.push_back(msSince(start));
        const auto buildStart = std::chrono::steady_clock::now();
        const RenderScene rs = RenderSceneBuilder::build(r.scene);
        buildMs.push_back(msSince(buildStart));
        totalMs.push_back(msSince(start));
        if (i == 0) {
            for (const std::string& w : r.warnings)
                std::fprintf(stderr, "lucent: warning: %s\n", w.c_str());
            peakFirst = procStatusBytes("VmHWM");
            // What stays while the scene is open; peak minus this is transient (decoder buffers).
            // glibc keeps freed heap pages mapped: trimmed first, so they are not counted as held.
#ifdef __GLIBC__
            malloc_trim(0);
#endif
            rssLoaded = procStatusBytes("VmRSS");
            size = decodedSize(r.scene);
            // Textures share the scene's pixels: only vertices and indices are the build's own.
            renderBytes = bytesOf(rs.vertices) + bytesOf(rs.indices);
            triangles = rs.triangleCount();
        }
    }
    // The kernel's RSS counters are per-CPU and folded in lazily, so a later VmHWM can read a few
    // pages below an earlier one; the peak over all repeats is at least the first one's.
    const long long peakAll = std::max(procStatusBytes("VmHWM"), peakFirst);
    const double ratio = size.total() > 0 && peakFirst >= 0 ? double(peakFirst - rssBefore) / double(size.total()) : 0.0;
    const double residentRatio =
        size.total() > 0 && rssLoaded >= 0 ? double(rssLoaded - rssBefore) / double(size.total()) : 0.0;
    const std::string name = path.empty() ? std::string("(built-in scene)") : std::filesystem::path(path).filename().string();

    if (json) {
        QJsonObject o{{"scene", QString::fromStdString(name)},
                      {"repeats", repeat},
                      {"triangles", qint64(triangles)},
                      {"loadMsMedian", median(totalMs)},
                      {"loadMsMin", *std::min_element(totalMs.begin(), totalMs.end())},
                      {"importMsMedian", median(importMs)},
                      {"buildMsMedian", median(buildMs)},
                      {"rssBeforeBytes", rssBefore},
                      {"rssBeforeFileBytes", rssBeforeFiles},
                      {"peakRssBytes", peakFirst},
                      {"peakRssAllRepeatsBytes", peakAll},
                      {"loadedRssBytes", rssLoaded},
                      {"decodedBytes", qint64(size.total())},
                      {"geometryBytes", qint64(size.geometry)},
                      {"animationBytes", qint64(size.animation)},
                      {"pixelBytes", qint64(size.pixels)},
                      {"images", size.images},
                      {"imagesDecoded", size.imagesDecoded},
                      {"encodedImageBytes", qint64(size.encoded)},
                      {"renderSceneBytes", qint64(renderBytes)},
                      {"peakIncreaseOverDecoded", ratio},
                      {"loadedIncreaseOverDecoded", residentRatio}};
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
        return 0;
    }
    std::printf("scene                %s (%zu triangles)\n", name.c_str(), triangles);
    std::printf("repeats              %d\n", repeat);
    std::printf("load ms              median %.1f, min %.1f (import with image decoding %.1f + render build %.1f, medians)\n",
                median(totalMs), *std::min_element(totalMs.begin(), totalMs.end()), median(importMs), median(buildMs));
    std::printf("rss before MiB       %.1f (%.1f of it mapped files: the libraries)\n", mib(rssBefore), mib(rssBeforeFiles));
    std::printf("peak rss MiB         %.1f (first load; %.1f after all repeats)\n", mib(peakFirst), mib(peakAll));
    std::printf("loaded rss MiB       %.1f (scene and render input held; the rest of the peak was transient)\n",
                mib(rssLoaded));
    std::printf("decoded MiB          %.1f (geometry %.1f, animation %.1f, pixels %.1f, encoded images %.1f)\n",
                mib(size.total()), mib(size.geometry), mib(size.animation), mib(size.pixels), mib(size.encoded));
    std::printf("images               %d, %d decoded\n", size.images, size.imagesDecoded);
    std::printf("render input MiB     %.1f (vertices and indices; textures share the pixels)\n", mib(renderBytes));
    std::printf("peak increase/decoded %.2f (loaded increase/decoded %.2f)\n", ratio, residentRatio);
    return 0;
}

} // namespace lucent
