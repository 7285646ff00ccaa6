#include "PathTraceRender.h"

#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "document/AnimationEvaluator.h"
#include "document/RenderSceneBuilder.h"
#include "denoise/Denoiser.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/EnvironmentMap.h"
#include "scene/AtmosphereSky.h"
#include "pathtrace/FilmFile.h"
#include "pathtrace/GpuPathTracer.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <type_traits>

namespace lucent {

namespace {

/// Passes until the sample count or the time budget is reached; the film written to `output`.
template <class Tracer>
void runPasses(Tracer& tracer, const HeadlessRenderRequest& req, double bvhSeconds)
{
    auto t1 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(); };
    int samples = 0;
    do {
        tracer.renderPass();
        ++samples;
        if constexpr (std::is_same_v<Tracer, GpuPathTracer>) {
            if (req.seconds > 0.0)
                glFinish(); // passes are queued: wait for them to measure the time spent
        }
    } while (req.seconds > 0.0 ? elapsed() < req.seconds : samples < req.samples);
    const Film film = tracer.film();
    double s = elapsed();
    double pixelSamples = double(film.samples()) * req.width * req.height;
    if constexpr (std::is_same_v<Tracer, CpuPathTracer>)
        std::printf("path traced %d spp in %.2f s (BVH %.2f s): %.3g samples/s, %.3g rays/s\n", film.samples(), s,
                    bvhSeconds, pixelSamples / s, double(tracer.rayCount()) / s);
    else
        std::printf("path traced %d spp on the GPU in %.2f s (BVH %.2f s): %.3g samples/s\n", film.samples(), s,
                    bvhSeconds, pixelSamples / s);
    std::vector<float> denoised;
    if (req.denoise) {
        auto image = [&](std::vector<float> rgb) { return DenoiseImage(film.width(), film.height(), std::move(rgb)); };
        auto t2 = std::chrono::steady_clock::now();
        Denoiser denoiser;
        DenoiseResult r = denoiser.denoise(image(film.radianceImage()), image(film.albedoImage()), image(film.normalImage()),
                                           image(film.emissionImage()), film.luminanceVarianceImage());
        denoised = std::move(r.image.rgb);
        std::printf("denoised (%s) in %.2f s%s%s\n", r.method.c_str(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count(), r.message.empty() ? "" : ": ",
                    r.message.c_str());
    }
    const std::vector<float>* beauty = req.denoise ? &denoised : nullptr;
    std::string ext = std::filesystem::path(req.output).extension().string();
    if (ext == ".exr" || ext == ".EXR")
        writeFilmExr(req.output, film, true, beauty);
    else
        writeFilmDisplay(req.output, film, req.render.exposure, beauty, req.render.tonemapper);
}

} // namespace

std::string renderPathTracedToFile(const Scene& scene, const HeadlessRenderRequest& req)
{
    try {
        Pose pose;
        if (req.animation >= 0) {
            if (req.animation >= int(scene.animations.size()))
                return "the scene has no animation " + std::to_string(req.animation) + " (it has " +
                       std::to_string(scene.animations.size()) + ")";
            pose = AnimationEvaluator::evaluate(scene, scene.animations[req.animation], req.time);
        }
        RenderScene rs = RenderSceneBuilder::build(scene, &pose);
        const RenderCamera camera = RenderSceneBuilder::renderCamera(scene, req.cameraName, pose, pose.empty() ? &rs : nullptr);
        std::shared_ptr<const EnvironmentMap> environmentMap;
        if (!req.environmentFile.empty()) {
            std::string error;
            std::optional<EnvironmentMap> map = EnvironmentMap::load(req.environmentFile, error);
            if (!map)
                return error;
            map->setStrength(req.environmentStrength);
            map->setRotation(glm::radians(req.environmentRotation));
            environmentMap = std::make_shared<const EnvironmentMap>(std::move(*map));
        } else if (req.render.atmosphere && !req.hasEnvironment) {
            // The atmosphere's sky, the one the raster draws behind the scene, is the environment.
            environmentMap = AtmosphereSky::environment(rs);
        }
        auto t0 = std::chrono::steady_clock::now();
        SceneBvhOptions bvhOptions;
        bvhOptions.mergeForCpu = req.backend != "gpu";
        SceneBvh bvh(bvhOptions);
        bvh.build(rs);
        PathTraceSettings settings;
        settings.maxBounces = req.maxBounces;
        settings.seed = req.seed;
        settings.traversalHeat = req.heat;
        settings.sortRays = req.sortRays;
        if (req.hasEnvironment)
            settings.environment = glm::vec3(req.environment[0], req.environment[1], req.environment[2]) * req.environmentStrength;
        else if (req.environmentStrength != 1.0f)
            settings.environment = rs.skyAmbient * req.environmentStrength;
        settings.environmentMap = environmentMap;
        PathTraceScene pts(rs, bvh, settings);
        double bvhSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (req.backend == "gpu") {
            EglContext context;
            GpuPathTracer tracer(pts, camera, req.width, req.height, settings, findShaderRoot());
            runPasses(tracer, req, bvhSeconds);
        } else {
            CpuPathTracer tracer(pts, camera, req.width, req.height, settings);
            runPasses(tracer, req, bvhSeconds);
        }
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

} // namespace lucent
