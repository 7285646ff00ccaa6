#include "RasterBenchCommand.h"

#include "Renderer.h"
#include "SceneArgument.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "passes/CullPass.h"
#include "document/RenderSceneBuilder.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>

namespace lucent {
namespace {

int usageError(const char* message)
{
    std::fprintf(stderr,
                 "lucent bench: %s\nusage: lucent bench raster [SCENE] [--width W --height H] [--frames N] [--json]\n",
                 message);
    return 2;
}

struct Variant
{
    const char* name;
    std::function<void(RenderSettings&)> configure;
    bool redrawShadowMaps = false; ///< the lights touched every frame, as an animated light does
    bool drawCounts = true;        ///< batches drawn through their draw counts where the GL can
};

struct Result
{
    double medianMs = 0, minMs = 0;
    int drawCalls = 0;
    long long triangles = 0;
    int shadowMapRenders = 0;
    long long drawnRecords = 0; ///< (instance, primitive) draws the culling left, summed over frames
};

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2.0;
}

/// The camera at the scene box's centre, level, turned `turn` (0-1) of the way round: an
/// interior view in which part of the scene is behind the camera or beside the frustum.
RenderCamera insideCamera(const RenderScene& s, float turn)
{
    glm::vec3 lo, hi;
    s.worldBounds(lo, hi);
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float angle = 6.2831853f * turn;
    const glm::vec3 dir(std::cos(angle), -0.15f, std::sin(angle));
    RenderCamera c;
    c.yfov = 1.0f;
    const float size = glm::length(hi - lo);
    c.znear = std::max(size * 1e-4f, 1e-4f);
    c.zfar = std::max(size * 2.0f, 1.0f);
    c.view = glm::lookAt(centre, centre + dir, glm::vec3(0, 1, 0));
    return c;
}

} // namespace

int runRasterBenchCommand(const std::vector<std::string>& args)
{
    std::string path;
    int width = 1280, height = 720, frames = 24;
    bool json = false;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--json") {
            json = true;
        } else if (a == "--width" || a == "--height" || a == "--frames") {
            int* out = a == "--width" ? &width : a == "--height" ? &height : &frames;
            if (i + 1 >= args.size() || !parsePositive(args[++i], out))
                return usageError((a + " needs a positive integer").c_str());
        } else if (!a.empty() && a[0] == '-') {
            return usageError(("unknown option " + a).c_str());
        } else if (path.empty()) {
            path = a;
        } else {
            return usageError("more than one scene given");
        }
    }
    if (width > 8192 || height > 8192)
        return usageError("--width and --height go up to 8192");
    Scene scene;
    if (!loadSceneArgument(path, &scene))
        return 1;

    const std::vector<Variant> variants = {
        {"default (deferred, culled, cached shadow maps)", [](RenderSettings&) {}},
        {"no frustum culling", [](RenderSettings& s) { s.frustumCulling = false; }},
        {"shadow maps redrawn every frame", [](RenderSettings&) {}, true},
        {"ray-traced shadows", [](RenderSettings& s) { s.rayTracedShadows = true; }},
        {"VXGI (voxels cached, cones every frame)", [](RenderSettings& s) { s.vxgi = true; }},
        {"one indirect draw per primitive (no multi-draw)", [](RenderSettings& s) { s.multiDrawIndirect = false; }},
        {"Hi-Z occlusion culling (two phases)", [](RenderSettings& s) { s.occlusionCulling = true; }},
        {"Hi-Z culling, whole batches (no draw counts)", [](RenderSettings& s) { s.occlusionCulling = true; }, false,
         false},
    };
    std::vector<Result> results;
    int recordCount = 0;
    try {
        EglContext context;
        Renderer renderer(findShaderRoot());
        renderer.updateScene(RenderSceneBuilder::build(scene), RenderChangeAll);
        for (const Variant& v : variants) {
            renderer.settings() = RenderSettings{};
            v.configure(renderer.settings());
            renderer.cameraCull().setDrawCounts(v.drawCounts); // off where the GL lacks them
            // Two frames first: programs warm, the BVH or voxels built, the shadow maps drawn.
            for (int f = 0; f < 2; ++f)
                renderer.render(insideCamera(renderer.scene(), 0.0f), width, height);
            glFinish();
            std::vector<double> ms;
            Result r;
            for (int f = 0; f < frames; ++f) {
                if (v.redrawShadowMaps)
                    renderer.editScene([](RenderScene&) {}, RenderChangeLights);
                const auto t0 = std::chrono::steady_clock::now();
                renderer.render(insideCamera(renderer.scene(), float(f) / float(frames)), width, height);
                glFinish();
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
                r.drawCalls += renderer.stats().drawCalls;
                r.triangles += renderer.stats().triangles;
                r.shadowMapRenders += renderer.stats().shadowMapRenders;
                // Read after the clock stopped: the counter's read-back waits for the GPU.
                const CullPass& cull = renderer.cameraCull();
                r.drawnRecords += renderer.settings().frustumCulling ? cull.visibleCount() : cull.recordCount();
            }
            r.medianMs = median(ms);
            r.minMs = *std::min_element(ms.begin(), ms.end());
            results.push_back(r);
            recordCount = renderer.cameraCull().recordCount();
        }
        const std::string name = path.empty() ? std::string("(built-in scene)") : std::filesystem::path(path).filename().string();
        if (json) {
            QJsonArray rows;
            for (std::size_t i = 0; i < variants.size(); ++i)
                rows.append(QJsonObject{{"variant", variants[i].name},
                                        {"medianMs", results[i].medianMs},
                                        {"minMs", results[i].minMs},
                                        {"ratioToDefault", results[i].medianMs / results[0].medianMs},
                                        {"shadowMapRendersPerFrame", double(results[i].shadowMapRenders) / frames},
                                        {"drawCallsPerFrame", double(results[i].drawCalls) / frames},
                                        {"drawnPrimitivesPerFrame", double(results[i].drawnRecords) / frames}});
            QJsonObject out{{"scene", QString::fromStdString(name)}, {"width", width}, {"height", height},
                            {"frames", frames},  {"gl", QString::fromStdString(context.description())},
                            {"variants", rows}};
            std::fputs(QJsonDocument(out).toJson().constData(), stdout);
        } else {
            std::printf("%s, %dx%d, %d frames turning once round the scene's centre\nGL: %s\n\n", name.c_str(), width,
                        height, frames, context.description().c_str());
            std::printf("%-48s %10s %10s %8s %12s %12s %12s\n", "variant", "median ms", "min ms", "ratio", "maps/frame",
                        "calls/frame", "drawn/frame");
            for (std::size_t i = 0; i < variants.size(); ++i)
                std::printf("%-48s %10.2f %10.2f %8.2f %12.2f %12.1f %12.1f\n", variants[i].name, results[i].medianMs,
                            results[i].minMs, results[i].medianMs / results[0].medianMs,
                            double(results[i].shadowMapRenders) / frames, double(results[i].drawCalls) / frames,
                            double(results[i].drawnRecords) / frames);
            std::printf("\nratio: median frame time over the default's, the same process and camera path.\n"
                        "calls: GL draw calls (a multi-draw counts once); drawn: the camera's (instance, primitive)\n"
                        "draws left after culling, of %d.\n",
                        recordCount);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent bench raster: error: %s\n", e.what());
        return 1;
    }
    return 0;
}

} // namespace lucent
