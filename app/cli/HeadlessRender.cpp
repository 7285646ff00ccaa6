#include "HeadlessRender.h"

#include "ImageFile.h"
#include "PathTraceRender.h"
#include "Renderer.h"
#include "ShaderRoot.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"

#include <filesystem>

namespace lucent {

std::string renderSceneToFile(const Scene& scene, const HeadlessRenderRequest& req)
{
    if (req.width <= 0 || req.height <= 0 || req.width > 16384 || req.height > 16384)
        return "width and height must be between 1 and 16384";
    if (req.method == "pt")
        return renderPathTracedToFile(scene, req);
    if (req.method != "raster" && req.method != "vxgi")
        return "unknown render method \"" + req.method + "\" (raster, vxgi or pt)";
    try {
        EglContext context;
        Renderer renderer(findShaderRoot());
        Pose pose;
        if (req.animation >= 0) {
            if (req.animation >= int(scene.animations.size()))
                return "the scene has no animation " + std::to_string(req.animation) + " (it has " +
                       std::to_string(scene.animations.size()) + ")";
            pose = AnimationEvaluator::evaluate(scene, scene.animations[req.animation], req.time);
        }
        RenderScene rs = RenderSceneBuilder::build(scene, &pose);
        if (req.hasEnvironment) {
            // The path tracer's constant environment: the sky the ambient term and VXGI's
            // escaping cones see, so that the methods render the same lighting.
            const glm::vec3 env = glm::vec3(req.environment[0], req.environment[1], req.environment[2]) * req.environmentStrength;
            rs.skyAmbient = rs.groundAmbient = env;
            renderer.setConeSky(env);
        }
        renderer.updateScene(std::move(rs), RenderChangeAll);
        // raster: direct light and the ambient term; vxgi: direct light and cone traced indirect.
        renderer.settings() = req.render;
        renderer.settings().vxgi = req.method == "vxgi";
        if (req.voxelResolution > 0)
            renderer.settings().voxels.resolution = req.voxelResolution;
        if (req.hasGridBounds) {
            renderer.settings().voxels.automaticBounds = false;
            renderer.settings().voxels.min = req.gridMin;
            renderer.settings().voxels.max = req.gridMax;
        }
        const RenderCamera camera =
            RenderSceneBuilder::renderCamera(scene, req.cameraName, pose, pose.empty() ? &renderer.scene() : nullptr);
        renderer.render(camera, req.width, req.height);
        // VXGI and TAA: the frames their temporal accumulation averages, as a still viewport draws them.
        while (renderer.needsMoreFrames())
            renderer.render(camera, req.width, req.height);
        std::string ext = std::filesystem::path(req.output).extension().string();
        if (ext == ".exr" || ext == ".EXR")
            writeLinearImage(req.output, req.width, req.height, renderer.readLinear());
        else
            writeDisplayImage(req.output, req.width, req.height, renderer.readDisplay());
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

} // namespace lucent
