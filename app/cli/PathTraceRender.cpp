#include "PathTraceRender.h"

#include "bvh/SceneBvh.h"
#include "document/AnimationEvaluator.h"
#include "document/RenderSceneBuilder.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/FilmFile.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace lucent {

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
        RenderCamera camera;
        if (!RenderSceneBuilder::sceneCamera(scene, req.cameraName, &camera)) {
            if (!req.cameraName.empty())
                return "the scene has no camera named \"" + req.cameraName + "\"";
            camera = RenderSceneBuilder::framingCamera(rs);
        }
        auto t0 = std::chrono::steady_clock::now();
        SceneBvh bvh;
        bvh.build(rs);
        PathTraceSettings settings;
        settings.maxBounces = req.maxBounces;
        settings.seed = req.seed;
        if (req.hasEnvironment)
            settings.environment = glm::vec3(req.environment[0], req.environment[1], req.environment[2]);
        PathTraceScene pts(rs, bvh, settings);
        CpuPathTracer tracer(pts, camera, req.width, req.height, settings);
        auto t1 = std::chrono::steady_clock::now();
        auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(); };
        do {
            tracer.renderPass();
        } while (req.seconds > 0.0 ? elapsed() < req.seconds : tracer.film().samples() < req.samples);
        double s = elapsed();
        double bvhSeconds = std::chrono::duration<double>(t1 - t0).count();
        double pixelSamples = double(tracer.film().samples()) * req.width * req.height;
        std::printf("path traced %d spp in %.2f s (BVH %.2f s): %.3g samples/s, %.3g rays/s\n", tracer.film().samples(), s,
                    bvhSeconds, pixelSamples / s, double(tracer.rayCount()) / s);
        std::string ext = std::filesystem::path(req.output).extension().string();
        if (ext == ".exr" || ext == ".EXR")
            writeFilmExr(req.output, tracer.film());
        else
            writeFilmDisplay(req.output, tracer.film());
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

} // namespace lucent
