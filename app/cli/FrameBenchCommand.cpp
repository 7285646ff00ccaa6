#include "FrameBenchCommand.h"

#include "Renderer.h"
#include "SceneArgument.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "io/AtomicFile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace lucent {
namespace {

int usageError(const char* message)
{
    std::fprintf(stderr,
                 "lucent bench: %s\nusage: lucent bench frame [SCENE] [--size WxH] [--frames N] [--warmup N] [--vxgi]\n"
                 "                          [--bloom] [--ssao] [--ssr [--ssr-linear]] [--atmosphere] [--fog] [--oit] [--taa]\n"
                 "                          [--render-scale S]\n"
                 "                          [--shadows on|off]\n"
                 "                          [--json FILE]\n",
                 message);
    return 2;
}

bool parseCount(const std::string& text, int* out) // 0 or more
{
    int v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v < 0)
        return false;
    *out = v;
    return true;
}

bool parseSize(const std::string& text, int* w, int* h)
{
    const std::size_t x = text.find('x');
    return x != std::string::npos && parsePositive(text.substr(0, x), w) && parsePositive(text.substr(x + 1), h) &&
           *w <= 8192 && *h <= 8192;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

double minOf(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

double msSince(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

/// One pass's samples over the measured frames.
struct PassSamples
{
    std::vector<double> gpu;      ///< pipelined frames: GL_TIME_ELAPSED (or the CPU clock without queries)
    std::vector<double> finished; ///< finished frames: the pass run to its end alone, wall clock
    int runs = 0;                 ///< pipelined frames it ran in
    int untimed = 0;              ///< of those, frames whose query answer was impossible (not in gpu)
};

/// One measured frame, as the JSON's perFrame lists it.
struct FrameSample
{
    double wallMs = 0, cpuMs = 0, gpuSumMs = 0;  ///< pipelined
    double finishedWallMs = 0, finishedSumMs = 0; ///< passes run to their ends: wall clock
    double finishedGpuSumMs = 0;                  ///< and their queries
};

} // namespace

int runFrameBenchCommand(const std::vector<std::string>& args)
{
    std::string path, jsonPath;
    int width = 1280, height = 720, frames = 20, warmup = 3;
    bool ssrLinear = false;
    bool vxgi = false, bloom = false, shadows = true, taa = false, ssao = false, ssr = false, atmosphere = false, fog = false,
         oit = false;
    float renderScale = 1.0f;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--size") {
            if (i + 1 >= args.size() || !parseSize(args[++i], &width, &height))
                return usageError("--size needs WxH, each from 1 to 8192");
        } else if (a == "--frames") {
            if (i + 1 >= args.size() || !parsePositive(args[++i], &frames))
                return usageError("--frames needs a positive integer");
        } else if (a == "--warmup") {
            if (i + 1 >= args.size() || !parseCount(args[++i], &warmup))
                return usageError("--warmup needs a count (0 or more)");
        } else if (a == "--shadows") {
            if (i + 1 >= args.size() || (args[i + 1] != "on" && args[i + 1] != "off"))
                return usageError("--shadows needs on or off");
            shadows = args[++i] == "on";
        } else if (a == "--json") {
            if (i + 1 >= args.size())
                return usageError("--json needs a file");
            jsonPath = args[++i];
        } else if (a == "--vxgi") {
            vxgi = true;
        } else if (a == "--bloom") {
            bloom = true;
        } else if (a == "--taa") {
            taa = true;
        } else if (a == "--ssr") {
            ssr = true;
        } else if (a == "--ssr-linear") {
            ssr = true;
            ssrLinear = true;
        } else if (a == "--atmosphere") {
            atmosphere = true;
        } else if (a == "--fog") {
            fog = true;
        } else if (a == "--oit") {
            oit = true;
        } else if (a == "--ssao") {
            ssao = true;
        } else if (a == "--render-scale") {
            char* end = nullptr;
            renderScale = i + 1 < args.size() ? std::strtof(args[++i].c_str(), &end) : 0.0f;
            if (!end || *end || !(renderScale >= RenderSettings::kMinRenderScale && renderScale <= 1.0f))
                return usageError("--render-scale needs a number from 0.5 to 1");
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

    try {
        EglContext context;
        Renderer renderer(findShaderRoot());
        renderer.updateScene(RenderSceneBuilder::build(scene), RenderChangeAll);
        renderer.settings().vxgi = vxgi;
        renderer.settings().bloom = bloom;
        renderer.settings().taa = taa;
        renderer.settings().ssr = ssr;
        renderer.settings().ssrHierarchical = !ssrLinear;
        renderer.settings().atmosphere = atmosphere;
        renderer.settings().volumetric = fog;
        renderer.settings().oit = oit;
        renderer.settings().ssao = ssao;
        renderer.settings().renderScale = renderScale;
        renderer.settings().shadows = shadows;
        const RenderCamera camera = RenderSceneBuilder::renderCamera(scene, {}, Pose{}, &renderer.scene());
        gl::Framebuffer target; // present() draws here, as the viewport's own framebuffer
        target.create(width, height, {GL_RGBA8}, 0);

        std::vector<std::string> order;         ///< pass names as first seen
        std::map<std::string, PassSamples> passes;
        std::vector<std::string> warmupOnly;    ///< ran in the warm-up, in no measured frame
        std::vector<FrameSample> samples(static_cast<std::size_t>(frames));
        gl::GpuTimer& timer = renderer.passTimer();
        // One frame: started on an idle GPU, ended by glFinish, its timer queries waited for.
        auto frame = [&](bool finishPasses, double* cpuMs, double* wallMs) -> const FrameTimings& {
            timer.setFinishPasses(finishPasses);
            glFinish();
            const auto t0 = std::chrono::steady_clock::now();
            renderer.render(camera, width, height);
            renderer.present(target.id(), width, height);
            *cpuMs = msSince(t0);
            glFinish();
            *wallMs = msSince(t0);
            timer.finishFrame();
            return renderer.passTimings();
        };
        double cpu = 0, wall = 0;
        std::vector<std::string> warmupNames;
        for (int f = 0; f < warmup; ++f)
            for (const PassTiming& p : frame(false, &cpu, &wall).passes)
                if (std::find(warmupNames.begin(), warmupNames.end(), p.name) == warmupNames.end())
                    warmupNames.push_back(p.name);
        bool queries = timer.hasQueries();
        auto note = [&](const std::string& name) -> PassSamples& {
            if (!passes.count(name))
                order.push_back(name);
            return passes[name];
        };
        for (FrameSample& s : samples) {
            const FrameTimings& t = frame(false, &s.cpuMs, &s.wallMs);
            queries = queries && t.gpuQueries;
            for (const PassTiming& p : t.passes) {
                PassSamples& ps = note(p.name);
                ++ps.runs;
                if (p.gpuTimed || !t.gpuQueries)
                    ps.gpu.push_back(p.gpuMs);
                else
                    ++ps.untimed; // its gpuMs is the CPU's clock: kept out of the GPU figures
                s.gpuSumMs += p.gpuMs;
            }
        }
        for (FrameSample& s : samples) {
            const FrameTimings& t = frame(true, &cpu, &s.finishedWallMs);
            for (const PassTiming& p : t.passes) {
                note(p.name).finished.push_back(p.cpuMs);
                s.finishedSumMs += p.cpuMs;
                s.finishedGpuSumMs += p.gpuMs;
            }
        }
        timer.setFinishPasses(false);
        for (const std::string& n : warmupNames)
            if (!passes.count(n))
                warmupOnly.push_back(n);

        auto column = [&](double FrameSample::*field) {
            std::vector<double> v;
            for (const FrameSample& s : samples)
                v.push_back(s.*field);
            return v;
        };
        const double gpuTotal = median(column(&FrameSample::gpuSumMs));
        const double finishedTotal = median(column(&FrameSample::finishedWallMs));
        const GlCapabilities& caps = renderer.capabilities();
        const std::string name = path.empty() ? std::string("(built-in scene)") : std::filesystem::path(path).filename().string();
        const char* method = vxgi ? "VXGI" : "raster";

        std::printf("%s, %dx%d, %d frames after %d warm-up; %s, bloom %s, ssao %s, ssr %s, atmosphere %s, fog %s, taa %s, render scale %g, shadows %s\n"
                    "GL: %s, %s; timer queries: %s\n\n",
                    name.c_str(), width, height, frames, warmup, method, bloom ? "on" : "off", ssao ? "on" : "off",
                    ssr ? (ssrLinear ? "linear" : "on") : "off", atmosphere ? "on" : "off", fog ? "on" : "off", taa ? "on" : "off", double(renderScale), shadows ? "on" : "off",
                    caps.renderer.c_str(), caps.version.c_str(),
                    queries ? "yes" : "none (GPU columns are the CPU clock around each pass's calls)");
        std::printf("%-10s %5s %11s %9s %7s %15s %7s\n", "pass", "runs", "GPU median", "GPU min", "share",
                    "finished median", "share");
        for (const std::string& n : order) {
            const PassSamples& p = passes[n];
            const double g = median(p.gpu), fin = median(p.finished);
            std::printf("%-10s %5d %11.3f %9.3f %6.1f%% %15.3f %6.1f%%\n", n.c_str(), p.runs, g, minOf(p.gpu),
                        gpuTotal > 0 ? 100.0 * g / gpuTotal : 0.0, fin, finishedTotal > 0 ? 100.0 * fin / finishedTotal : 0.0);
        }
        std::printf("%-10s %5s %11.3f %9.3f %7s %15.3f\n", "passes", "", gpuTotal, minOf(column(&FrameSample::gpuSumMs)), "",
                    median(column(&FrameSample::finishedSumMs)));
        std::printf("\nframe: wall %.3f ms median (%.3f min), CPU %.3f ms median in render() + present(); "
                    "passes finished one by one: wall %.3f ms median\n",
                    median(column(&FrameSample::wallMs)), minOf(column(&FrameSample::wallMs)),
                    median(column(&FrameSample::cpuMs)), finishedTotal);
        for (const std::string& n : order)
            if (passes[n].untimed > 0)
                std::printf("%s: the driver's GPU time was impossible in %d of %d frames (kept out of its GPU "
                            "figures)\n", n.c_str(), passes[n].untimed, passes[n].runs);
        if (!warmupOnly.empty()) {
            std::printf("cached, drawn only in the warm-up:");
            for (const std::string& n : warmupOnly)
                std::printf(" %s", n.c_str());
            std::printf("\n");
        }
        std::printf("GPU: timer queries in frames drawn as the editor draws them; share: of the passes' sum.\n"
                    "finished: each pass run to its end (glFinish) alone, wall clock; share: of that frame's wall time.\n");
        if (caps.softwareRasterizer)
            std::printf("Software rasterizer: its timer queries time the submitting thread; a draw still binned "
                        "when its query ends\n(rasterized later, at a flush) reads short there, and in pipelined frames\n"
                        "one pass's query can overlap the next one's: the finished columns are the passes' whole costs.\n");

        if (!jsonPath.empty()) {
            QJsonArray rows, perFrame, cached;
            for (const std::string& n : order) {
                const PassSamples& p = passes[n];
                rows.append(QJsonObject{{"name", QString::fromStdString(n)},
                                        {"runs", p.runs},
                                        {"gpuUntimed", p.untimed},
                                        {"gpuMedianMs", median(p.gpu)},
                                        {"gpuMinMs", minOf(p.gpu)},
                                        {"gpuShare", gpuTotal > 0 ? median(p.gpu) / gpuTotal : 0.0},
                                        {"finishedMedianMs", median(p.finished)},
                                        {"finishedMinMs", minOf(p.finished)},
                                        {"finishedShare", finishedTotal > 0 ? median(p.finished) / finishedTotal : 0.0}});
            }
            for (const FrameSample& s : samples)
                perFrame.append(QJsonObject{{"wallMs", s.wallMs},
                                            {"cpuMs", s.cpuMs},
                                            {"gpuSumMs", s.gpuSumMs},
                                            {"finishedWallMs", s.finishedWallMs},
                                            {"finishedSumMs", s.finishedSumMs},
                                            {"finishedGpuSumMs", s.finishedGpuSumMs}});
            for (const std::string& n : warmupOnly)
                cached.append(QString::fromStdString(n));
            const QJsonObject frame{{"gpuSumMedianMs", gpuTotal},
                                    {"wallMedianMs", median(column(&FrameSample::wallMs))},
                                    {"wallMinMs", minOf(column(&FrameSample::wallMs))},
                                    {"cpuMedianMs", median(column(&FrameSample::cpuMs))},
                                    {"finishedWallMedianMs", finishedTotal}};
            const QJsonObject out{{"scene", QString::fromStdString(name)},
                                  {"width", width},
                                  {"height", height},
                                  {"frames", frames},
                                  {"warmup", warmup},
                                  {"method", method},
                                  {"bloom", bloom},
                                  {"ssao", ssao},
                                  {"taa", taa},
                                  {"ssr", ssr},
                                  {"atmosphere", atmosphere},
                                  {"fog", fog},
                                  {"renderScale", renderScale},
                                  {"shadows", shadows},
                                  {"glRenderer", QString::fromStdString(caps.renderer)},
                                  {"glVersion", QString::fromStdString(caps.version)},
                                  {"timerQueries", queries},
                                  {"softwareRasterizer", caps.softwareRasterizer},
                                  {"passes", rows},
                                  {"cachedPasses", cached},
                                  {"frame", frame},
                                  {"perFrame", perFrame}};
            const std::string error = writeFileAtomically(jsonPath, QJsonDocument(out).toJson().toStdString());
            if (!error.empty()) {
                std::fprintf(stderr, "lucent bench frame: error: %s\n", error.c_str());
                return 1;
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent bench frame: error: %s\n", e.what());
        return 1;
    }
    return 0;
}

} // namespace lucent
