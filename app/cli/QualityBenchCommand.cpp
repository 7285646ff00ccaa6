#include "QualityBenchCommand.h"

#include "GlCapabilities.h"
#include "ImageFile.h"
#include "Renderer.h"
#include "SceneArgument.h"
#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "denoise/Denoiser.h"
#include "document/RenderSceneBuilder.h"
#include "io/AtomicFile.h"
#include "metrics/ImageMetrics.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/GpuPathTracer.h"
#include "quality/QualityChart.h"
#include "quality/QualityJson.h"

#include <QApplication>
#include <QCryptographicHash>
#include <QJsonDocument>
#include <QJsonObject>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <type_traits>

namespace lucent {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Part of every reference's cache key: bump it when the path tracer's estimator changes what a
/// converged image is (a new BSDF, light sampling that was biased), so old references are not reused.
constexpr const char* kReferenceRendererVersion = "lucent-pt-reference-1";
constexpr int kMaxBounces = 8;
/// The reference's random streams differ from those of the renders it judges (seed 0): with the
/// same seed the first 256 passes of the reference would be the 256 spp render's own samples,
/// and its error would read lower than it is.
constexpr std::uint32_t kReferenceSeed = 0x9e3779b9u;
constexpr std::uint32_t kMethodSeed = 0;

const char* kUsage =
    "usage: lucent bench quality [SCENE...] [--json FILE] [--chart FILE.png [--chart-metric relmse|rmse|flip|ssim]]\n"
    "                            [--camera NAME] [--width W --height H] [--reference-spp N]\n"
    "                            [--reference-backend auto|gpu|cpu] [--cpu-max-spp N] [--cache DIR] [--quick]\n"
    "  --camera NAME  look through the scene camera of that node or camera name (default: the\n"
    "                 scene's first camera, else a framing of the scene)\n"
    "  stderr gets a line \"progress N/M METHOD SETTING BACKEND\" as each row is measured (N of M\n"
    "  rows over all scenes) and \"progress N/M reference rendering|cached\" before each scene's rows\n";

int usageError(const std::string& message)
{
    std::fprintf(stderr, "lucent bench quality: %s\n%s", message.c_str(), kUsage);
    return 2;
}

struct Options
{
    std::vector<std::string> scenes; ///< empty: the built-in scene
    std::string json, cache;
    std::string chart;                ///< the error-against-time PNG; empty: none
    std::string chartMetric = "relmse";
    std::string camera;               ///< a scene camera's node or camera name; empty: the default
    int width = 320, height = 180;
    int referenceSpp = 1024;
    /// auto: the CPU on a software GL (llvmpipe: about 6x faster there), else the GPU.
    std::string referenceBackend = "auto";
    int cpuMaxSpp = 16;
    bool quick = false;
};

/// A linear RGB image, rows top-down (Film::radianceImage's layout): every image is brought to
/// this before it is compared, so rows and channels line up.
struct Image
{
    int width = 0, height = 0;
    std::vector<float> rgb;
};

/// RGBA rows bottom-up (Renderer::readLinear) or top-down (readImageRgba) to RGB top-down.
Image fromRgba(const std::vector<float>& rgba, int w, int h, bool bottomUp)
{
    Image out{w, h, std::vector<float>(std::size_t(w) * h * 3)};
    for (int y = 0; y < h; ++y) {
        const int sy = bottomUp ? h - 1 - y : y;
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                out.rgb[(std::size_t(y) * w + x) * 3 + c] = rgba[(std::size_t(sy) * w + x) * 4 + c];
    }
    return out;
}

/// RGB top-down to RGBA bottom-up, as writeLinearImage takes it.
std::vector<float> toRgbaBottomUp(const Image& im)
{
    std::vector<float> rgba(std::size_t(im.width) * im.height * 4, 1.0f);
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x)
            for (int c = 0; c < 3; ++c)
                rgba[(std::size_t(im.height - 1 - y) * im.width + x) * 4 + c] = im.rgb[(std::size_t(y) * im.width + x) * 3 + c];
    return rgba;
}

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The rows a scene gets, in the order they are measured: what the progress lines count.
struct RowPlan
{
    std::vector<int> grids, gpuSpps, denoiseSpps, cpuSpps;
    /// The raster rows: direct alone, with TAA, and upscaled from half scale by TAA.
    static constexpr int kRasterRows = 3;
    int rows() const { return int(kRasterRows + grids.size() + gpuSpps.size() + cpuSpps.size() + denoiseSpps.size()); }
};

RowPlan planRows(const Options& opt)
{
    RowPlan p;
    p.grids = opt.quick ? std::vector<int>{64} : std::vector<int>{64, 128, 256, 384};
    p.gpuSpps = opt.quick ? std::vector<int>{1, 4} : std::vector<int>{1, 4, 16, 64, 256};
    // Denoised counts are among the GPU's: the denoiser takes the GPU film at that count.
    p.denoiseSpps = opt.quick ? std::vector<int>{1, 4} : std::vector<int>{1, 4, 16};
    for (int spp : p.gpuSpps)
        if (spp <= opt.cpuMaxSpp)
            p.cpuSpps.push_back(spp);
    return p;
}

/// "progress N/M METHOD SETTING BACKEND" on stderr as each row is done, for whoever runs the
/// bench as a child (the editor's Charts dock) to show how far it is. A line of its own, flushed.
class Progress
{
public:
    explicit Progress(int total) : m_total(total) {}
    void reference(bool cached)
    {
        std::fprintf(stderr, "progress %d/%d reference %s\n", m_done, m_total, cached ? "cached" : "rendering");
        std::fflush(stderr);
    }
    void row(const std::string& method, const std::string& setting, const std::string& backend)
    {
        std::fprintf(stderr, "progress %d/%d %s %s %s\n", ++m_done, m_total, method.c_str(), setting.c_str(),
                     backend.c_str());
        std::fflush(stderr);
    }

private:
    int m_done = 0;
    int m_total;
};

std::string defaultCacheDir()
{
    // XDG: a relative $XDG_CACHE_HOME is invalid and ignored.
    const char* xdg = std::getenv("XDG_CACHE_HOME");
    if (xdg && *xdg && fs::path(xdg).is_absolute())
        return (fs::path(xdg) / "lucent" / "references").string();
    const char* home = std::getenv("HOME");
    if (home && *home)
        return (fs::path(home) / ".cache" / "lucent" / "references").string();
    return (fs::temp_directory_path() / "lucent-references").string();
}

/// A scene to bench: its name in the records, the bytes that identify it and what it renders.
struct BenchScene
{
    std::string name;     ///< the file name, or "default"
    QByteArray identity;  ///< the file's bytes, or the built-in scene's name
    Scene scene;
};

/// The hash the reference is cached under: everything its pixels depend on. The geometry as
/// built is hashed too (RenderVertex is 72 bytes of floats, no padding), so an edited .bin or
/// a changed built-in scene misses the cache even when the main file's bytes are the same, and
/// so are the images' pixels.
std::string referenceKey(const BenchScene& s, const RenderScene& rs, const RenderCamera& cam, int w, int h, int spp,
                         const std::string& backend)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    auto addText = [&](const std::string& t) {
        hash.addData(QByteArrayView(t.data(), qsizetype(t.size())));
        hash.addData(QByteArrayView("\0", 1));
    };
    auto addBytes = [&](const void* p, std::size_t n) { hash.addData(QByteArrayView(static_cast<const char*>(p), qsizetype(n))); };
    addText(kReferenceRendererVersion);
    hash.addData(s.identity);
    addBytes(rs.vertices.data(), rs.vertices.size() * sizeof(RenderVertex));
    addBytes(rs.indices.data(), rs.indices.size() * sizeof(std::uint32_t));
    // Textures live in files of their own beside a .gltf: an edited texture must miss the cache
    // too. Their decoded pixels are what the render sees (the encoded bytes stand in for images
    // that failed to decode).
    for (const lucent::Image& image : s.scene.images) {
        if (image.pixels)
            addBytes(image.pixels->rgba.data(), image.pixels->rgba.size());
        else if (image.encoded)
            addBytes(image.encoded->data(), image.encoded->size());
        addText(image.uri);
    }
    addBytes(&cam.view, sizeof(cam.view));
    const float camFloats[4] = {cam.yfov, cam.znear, cam.zfar, cam.ymag};
    addBytes(camFloats, sizeof(camFloats));
    addText(cam.orthographic ? "ortho" : "persp");
    const std::int64_t ints[5] = {w, h, spp, kMaxBounces, kReferenceSeed};
    addBytes(ints, sizeof(ints));
    addText(backend);
    return hash.result().toHex().left(32).toStdString();
}

/// A film at each checkpoint of a progressive render, with the time its passes took.
struct Checkpoint
{
    int spp = 0;
    double seconds = 0.0; ///< the passes alone (film downloads excluded), GPU finished
    Film film{1, 1};
};

/// Renders passes up to the largest of `spps` (ascending), keeping the film at each. Every
/// pass has its own random stream (pixel, pass, bounce, seed), so the film after N passes is
/// exactly a fresh N-spp render.
template <class Tracer, class OnCheckpoint>
std::vector<Checkpoint> tracePasses(Tracer& tracer, const std::vector<int>& spps, OnCheckpoint onCheckpoint)
{
    std::vector<Checkpoint> out;
    double seconds = 0.0;
    int done = 0;
    constexpr bool gpu = std::is_same_v<Tracer, GpuPathTracer>;
    for (int spp : spps) {
        if constexpr (gpu)
            glFinish();
        const auto t = Clock::now();
        for (; done < spp; ++done)
            tracer.renderPass();
        if constexpr (gpu)
            glFinish(); // the passes are queued: wait for them before the clock stops
        seconds += secondsSince(t);
        out.push_back({spp, seconds, tracer.film()});
        onCheckpoint(spp);
    }
    return out;
}

template <class Tracer>
std::vector<Checkpoint> tracePasses(Tracer& tracer, const std::vector<int>& spps)
{
    return tracePasses(tracer, spps, [](int) {});
}

struct Reference
{
    Image image;
    double seconds = -1.0; ///< its render time; -1 where a cached one has no record of it
    bool cached = false;
    std::string path;
};

std::optional<Reference> readCachedReference(const fs::path& exr, const fs::path& sidecar, int w, int h)
{
    std::error_code ec;
    if (!fs::exists(exr, ec))
        return std::nullopt;
    Reference ref;
    try {
        int rw = 0, rh = 0;
        std::vector<float> rgba = readImageRgba(exr.string(), &rw, &rh);
        if (rw != w || rh != h)
            return std::nullopt;
        ref.image = fromRgba(rgba, w, h, false);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent bench quality: warning: cached reference %s unreadable (%s), rendering it again\n",
                     exr.string().c_str(), e.what());
        return std::nullopt;
    }
    std::ifstream in(sidecar, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const QJsonObject info = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
    if (info.value("seconds").isDouble())
        ref.seconds = info.value("seconds").toDouble();
    ref.cached = true;
    ref.path = exr.string();
    return ref;
}

/// Writes the reference under its key: the EXR through a temporary renamed into place (a
/// half-written file is never read as a reference), then its render time beside it.
void cacheReference(const Reference& ref, const fs::path& exr, const fs::path& sidecar, const BenchScene& s, int spp,
                    const std::string& backend)
{
    try {
        fs::create_directories(exr.parent_path());
        const fs::path tmp = exr.parent_path() / (exr.stem().string() + ".tmp" + std::to_string(getpid()) + ".exr");
        writeLinearImage(tmp.string(), ref.image.width, ref.image.height, toRgbaBottomUp(ref.image));
        fs::rename(tmp, exr);
        const QJsonObject info{{"scene", QString::fromStdString(s.name)}, {"width", ref.image.width},
                               {"height", ref.image.height}, {"spp", spp}, {"maxBounces", kMaxBounces},
                               {"backend", QString::fromStdString(backend)}, {"seconds", ref.seconds},
                               {"rendererVersion", kReferenceRendererVersion}};
        const std::string error = writeFileAtomically(sidecar.string(), QJsonDocument(info).toJson().toStdString());
        if (!error.empty())
            std::fprintf(stderr, "lucent bench quality: warning: %s\n", error.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent bench quality: warning: the reference was not cached: %s\n", e.what());
    }
}

/// The settings a row was made with and its image, before it is compared.
struct Row
{
    std::string method, setting, backend;
    int spp = 0;
    double seconds = 0.0;
    Image image;
};

struct SceneBench
{
    std::vector<QualityRecord> records;
    Reference reference;
    std::string cameraSource, denoiser;
    std::string referenceBackend; ///< gpu or cpu, "auto" resolved
    int vxgiFrames = 0;
};

SceneBench benchScene(const BenchScene& s, const Options& opt, Progress& progress)
{
    const int w = opt.width, h = opt.height;
    const RenderScene rs = RenderSceneBuilder::build(s.scene);
    // As `lucent render` chooses: the named camera, else the first, else a framing of the bounds.
    const RenderCamera camera = RenderSceneBuilder::renderCamera(s.scene, opt.camera, Pose{}, &rs);
    SceneBench out;
    RenderCamera first;
    if (!opt.camera.empty())
        out.cameraSource = "\"" + opt.camera + "\"";
    else if (RenderSceneBuilder::sceneCamera(s.scene, "", &first))
        out.cameraSource = "the scene's first camera";
    else
        out.cameraSource = "a framing of the scene's bounds";
    const RowPlan plan = planRows(opt);

    EglContext context;
    out.referenceBackend = opt.referenceBackend;
    if (out.referenceBackend == "auto")
        out.referenceBackend = GlCapabilities::probe().softwareRasterizer ? "cpu" : "gpu";
    SceneBvhOptions bvhOptions;
    bvhOptions.mergeForCpu = out.referenceBackend == "cpu";
    SceneBvh bvh(bvhOptions);
    bvh.build(rs);
    PathTraceSettings settings;
    settings.maxBounces = kMaxBounces;
    settings.seed = kMethodSeed;
    const PathTraceScene pts(rs, bvh, settings);

    // The reference, from the cache or rendered.
    const std::string key = referenceKey(s, rs, camera, w, h, opt.referenceSpp, out.referenceBackend);
    const fs::path cacheDir = opt.cache.empty() ? fs::path(defaultCacheDir()) : fs::path(opt.cache);
    const fs::path exr = cacheDir / (key + ".exr"), sidecar = cacheDir / (key + ".json");
    if (std::optional<Reference> cached = readCachedReference(exr, sidecar, w, h)) {
        out.reference = std::move(*cached);
        progress.reference(true);
    } else {
        progress.reference(false);
        PathTraceSettings refSettings = settings;
        refSettings.seed = kReferenceSeed;
        std::vector<Checkpoint> c;
        if (out.referenceBackend == "gpu") {
            GpuPathTracer tracer(pts, camera, w, h, refSettings, findShaderRoot());
            c = tracePasses(tracer, {opt.referenceSpp});
        } else {
            CpuPathTracer tracer(pts, camera, w, h, refSettings);
            c = tracePasses(tracer, {opt.referenceSpp});
        }
        out.reference.image = {w, h, c.back().film.radianceImage()};
        out.reference.seconds = c.back().seconds;
        out.reference.path = exr.string();
        cacheReference(out.reference, exr, sidecar, s, opt.referenceSpp, out.referenceBackend);
    }

    std::vector<Row> rows;
    // Raster and VXGI: each from a fresh upload (no voxels or shadow maps kept from the row
    // before), timed from the first frame to the last of VXGI's accumulation, GPU finished.
    {
        Renderer renderer(findShaderRoot());
        auto draw = [&](bool vxgi, int grid, int* frames, bool taa = false, float renderScale = 1.0f) {
            renderer.updateScene(RenderScene(rs), RenderChangeAll);
            renderer.settings() = RenderSettings{};
            renderer.settings().vxgi = vxgi;
            // TAA accumulates its jitter cycle as VXGI does its frames: both until needsMoreFrames().
            renderer.settings().taa = taa;
            renderer.settings().renderScale = renderScale;
            if (grid > 0)
                renderer.settings().voxels.resolution = grid;
            renderer.restartAccumulation();
            glFinish();
            const auto t = Clock::now();
            renderer.render(camera, w, h);
            *frames = 1;
            while (renderer.needsMoreFrames()) {
                renderer.render(camera, w, h);
                ++*frames;
            }
            glFinish();
            return secondsSince(t);
        };
        int frames = 0;
        // Untimed first: the driver compiles its shader variants on the first draws.
        draw(false, 0, &frames);
        draw(true, 64, &frames);
        Row raster{"raster", "direct", "gpu", 0, 0.0, {}};
        raster.seconds = draw(false, 0, &frames);
        raster.image = fromRgba(renderer.readLinear(), w, h, true);
        rows.push_back(std::move(raster));
        progress.row("raster", "direct", "gpu");
        // Anti-aliased over TAA's 16-offset cycle, and drawn at half scale (a quarter of the
        // pixels) and rebuilt by the temporal upscaler over its 64.
        for (const auto& [setting, scale] : {std::pair<const char*, float>{"taa", 1.0f}, {"taa, 1/2 scale", 0.5f}}) {
            Row r{"raster", setting, "gpu", 0, 0.0, {}};
            r.seconds = draw(false, 0, &frames, true, scale);
            r.image = fromRgba(renderer.readLinear(), w, h, true);
            progress.row(r.method, r.setting, r.backend);
            rows.push_back(std::move(r));
        }
        for (int grid : plan.grids) {
            Row r{"vxgi", "grid " + std::to_string(grid), "gpu", 0, 0.0, {}};
            r.seconds = draw(true, grid, &frames);
            out.vxgiFrames = frames;
            r.image = fromRgba(renderer.readLinear(), w, h, true);
            progress.row(r.method, r.setting, r.backend);
            rows.push_back(std::move(r));
        }
    }

    // Path tracing, progressive: the film at each sample count.
    const std::vector<int>& gpuSpps = plan.gpuSpps;
    const std::vector<int>& denoiseSpps = plan.denoiseSpps;
    const std::vector<int>& cpuSpps = plan.cpuSpps;
    auto sppRow = [&](const char* backend) {
        return [&progress, backend](int spp) { progress.row("pt", std::to_string(spp) + " spp", backend); };
    };
    std::vector<Checkpoint> gpu;
    {
        GpuPathTracer warm(pts, camera, w, h, settings, findShaderRoot());
        tracePasses(warm, {1}); // untimed: the driver's first compile of the kernels
        GpuPathTracer tracer(pts, camera, w, h, settings, findShaderRoot());
        gpu = tracePasses(tracer, gpuSpps, sppRow("gpu"));
    }
    for (const Checkpoint& c : gpu)
        rows.push_back({"pt", std::to_string(c.spp) + " spp", "gpu", c.spp, c.seconds, {w, h, c.film.radianceImage()}});
    if (!cpuSpps.empty()) {
        CpuPathTracer tracer(pts, camera, w, h, settings);
        for (const Checkpoint& c : tracePasses(tracer, cpuSpps, sppRow("cpu")))
            rows.push_back({"pt", std::to_string(c.spp) + " spp", "cpu", c.spp, c.seconds, {w, h, c.film.radianceImage()}});
    }
    // Denoised: the GPU film at that count, its time plus the denoiser's.
    Denoiser denoiser;
    out.denoiser = denoiser.description();
    for (const Checkpoint& c : gpu) {
        if (std::find(denoiseSpps.begin(), denoiseSpps.end(), c.spp) == denoiseSpps.end())
            continue;
        auto image = [&](std::vector<float> rgb) { return DenoiseImage(w, h, std::move(rgb)); };
        const auto t = Clock::now();
        DenoiseResult r = denoiser.denoise(image(c.film.radianceImage()), image(c.film.albedoImage()),
                                           image(c.film.normalImage()), image(c.film.emissionImage()),
                                           c.film.luminanceVarianceImage());
        const double seconds = c.seconds + secondsSince(t);
        rows.push_back({"pt-denoised", std::to_string(c.spp) + " spp", "gpu", c.spp, seconds, {w, h, std::move(r.image.rgb)}});
        progress.row("pt-denoised", std::to_string(c.spp) + " spp", "gpu");
    }

    metrics::MetricSettings metricSettings;
    metricSettings.exposure = RenderSettings{}.exposure;
    const metrics::ImageView reference(out.reference.image.rgb, w, h, 3);
    for (const Row& row : rows) {
        const metrics::ImageErrors e = metrics::compareImages(metrics::ImageView(row.image.rgb, w, h, 3), reference, metricSettings);
        out.records.push_back({s.name, row.method, row.setting, row.backend, row.seconds, row.spp, e.rmse, e.relMse, e.ssim, e.flip});
    }
    return out;
}

void printTable(const BenchScene& s, const SceneBench& b, const Options& opt)
{
    std::printf("scene %s, %dx%d, camera: %s\n", s.name.c_str(), opt.width, opt.height, b.cameraSource.c_str());
    const Reference& ref = b.reference;
    if (ref.cached)
        std::printf("reference: read from cache %s (%d spp, %s, %d bounces", ref.path.c_str(), opt.referenceSpp,
                    b.referenceBackend.c_str(), kMaxBounces);
    else
        std::printf("reference: rendered and cached as %s (%d spp, %s, %d bounces", ref.path.c_str(), opt.referenceSpp,
                    b.referenceBackend.c_str(), kMaxBounces);
    if (ref.seconds >= 0.0)
        std::printf(", rendered in %.2f s)\n", ref.seconds);
    else
        std::printf(", render time unknown)\n");
    std::printf("\n%-12s %-9s %-7s %10s %9s %10s %10s %7s %7s %9s\n", "method", "setting", "backend", "seconds", "x ref",
                "rmse", "relmse", "ssim", "flip", "err ratio");
    for (std::size_t i = 0; i < b.records.size(); ++i) {
        const QualityRecord& r = b.records[i];
        char ratio[32] = "-", errRatio[32] = "-";
        if (ref.seconds > 0.0)
            std::snprintf(ratio, sizeof ratio, "%.4f", r.seconds / ref.seconds);
        // pt rows: relative MSE over that of the same method and backend at the previous count.
        if (r.spp > 0 && i > 0) {
            const QualityRecord& p = b.records[i - 1];
            if (p.method == r.method && p.backend == r.backend && p.spp > 0 && p.relmse > 0.0)
                std::snprintf(errRatio, sizeof errRatio, "%.3f", r.relmse / p.relmse);
        }
        std::printf("%-12s %-9s %-7s %10.4f %9s %10.4g %10.4g %7.4f %7.4f %9s\n", r.method.c_str(), r.setting.c_str(),
                    r.backend.c_str(), r.seconds, ratio, r.rmse, r.relmse, r.ssim, r.flip, errRatio);
    }
    std::printf("\nseconds: the render alone, GPU finished (raster and vxgi from a fresh upload; vxgi: all %d\n"
                "accumulated frames; pt: the passes, progressive, film downloads excluded; pt-denoised: the pt time at\n"
                "that count plus the denoiser's). x ref: seconds over the reference's. err ratio: relmse over the\n"
                "previous count's. raster: direct light and the ambient term. denoiser: %s\n\n",
                b.vxgiFrames, b.denoiser.c_str());
}

} // namespace

int runQualityBenchCommand(const std::vector<std::string>& args)
{
    Options opt;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--json" || a == "--cache" || a == "--reference-backend" || a == "--chart" || a == "--chart-metric" ||
            a == "--camera") {
            if (i + 1 >= args.size() || args[i + 1].empty())
                return usageError(a + " needs a value");
            std::string& target = a == "--json" ? opt.json : a == "--cache" ? opt.cache : a == "--chart" ? opt.chart
                                  : a == "--chart-metric" ? opt.chartMetric : a == "--camera" ? opt.camera
                                                                                           : opt.referenceBackend;
            target = args[++i];
        } else if (a == "--width" || a == "--height" || a == "--reference-spp" || a == "--cpu-max-spp") {
            int* target = a == "--width" ? &opt.width : a == "--height" ? &opt.height : a == "--reference-spp" ? &opt.referenceSpp : &opt.cpuMaxSpp;
            if (i + 1 >= args.size() || !parsePositive(args[++i], target))
                return usageError(a + " needs a positive integer");
        } else if (a == "--quick") {
            opt.quick = true;
        } else if (!a.empty() && a[0] == '-') {
            return usageError("unknown option " + a);
        } else {
            opt.scenes.push_back(a);
        }
    }
    if (opt.width > 8192 || opt.height > 8192)
        return usageError("--width and --height go up to 8192");
    if (opt.width < 11 || opt.height < 11)
        return usageError("--width and --height must be at least 11 (SSIM's window)");
    if (opt.referenceBackend != "auto" && opt.referenceBackend != "gpu" && opt.referenceBackend != "cpu")
        return usageError("--reference-backend is auto, gpu or cpu");
    const std::optional<QualityMetric> chartMetric = QualityChart::metricFromName(opt.chartMetric);
    if (!chartMetric)
        return usageError("--chart-metric is relmse, rmse, flip or ssim");

    // Every scene loaded before any rendering: a bad path fails at once, not after an hour.
    std::vector<BenchScene> scenes;
    const std::vector<std::string> paths = opt.scenes.empty() ? std::vector<std::string>{""} : opt.scenes;
    for (const std::string& path : paths) {
        BenchScene s;
        if (path.empty()) {
            s.name = "default";
            s.identity = "built-in default scene";
        } else {
            s.name = fs::path(path).filename().string();
            std::ifstream in(path, std::ios::binary);
            s.identity = QByteArray::fromStdString(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
        }
        if (!loadSceneArgument(path, &s.scene))
            return 1;
        // A camera the scene lacks fails here too, before any scene is rendered.
        RenderCamera named;
        if (!opt.camera.empty() && !RenderSceneBuilder::sceneCamera(s.scene, opt.camera, &named)) {
            std::fprintf(stderr, "lucent bench quality: error: %s has no camera named \"%s\"\n", s.name.c_str(),
                         opt.camera.c_str());
            return 1;
        }
        scenes.push_back(std::move(s));
    }

    std::vector<QualityRecord> records;
    Progress progress(planRows(opt).rows() * int(scenes.size()));
    try {
        for (const BenchScene& s : scenes) {
            const SceneBench b = benchScene(s, opt, progress);
            printTable(s, b, opt);
            std::fflush(stdout);
            records.insert(records.end(), b.records.begin(), b.records.end());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent bench quality: error: %s\n", e.what());
        return 1;
    }

    // The records are written before the chart: a chart that fails (no display and no offscreen
    // platform) must not lose minutes of measurements.

    if (!opt.json.empty()) {
        const std::string error = QualityJson::write(opt.json, records);
        if (!error.empty()) {
            std::fprintf(stderr, "lucent bench quality: error: %s\n", error.c_str());
            return 1;
        }
        std::printf("records written to %s\n", opt.json.c_str());
    }
    if (!opt.chart.empty()) {
        static int argc = 1;
        static char name[] = "lucent";
        static char* argv[] = {name, nullptr};
        const auto app = QualityChart::ensureGuiApplication(argc, argv); // Qt Charts draws with widgets
        QualityChartOptions chartOptions;
        chartOptions.metric = *chartMetric;
        QString error;
        QStringList warnings;
        const bool ok = QualityChart::writePng(records, chartOptions, QString::fromStdString(opt.chart), &error, &warnings);
        for (const QString& w : warnings)
            std::fprintf(stderr, "lucent bench quality: chart: %s\n", w.toLocal8Bit().constData());
        if (!ok) {
            std::fprintf(stderr, "lucent bench quality: chart: %s\n", error.toLocal8Bit().constData());
            return 1;
        }
        std::printf("chart written to %s\n", opt.chart.c_str());
    }
    return 0;
}

} // namespace lucent
