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
    if (req.method != "raster")
        return "unknown render method \"" + req.method + "\" (raster or pt)";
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
        renderer.updateScene(RenderSceneBuilder::build(scene, &pose), RenderChangeAll);
        RenderCamera camera;
        if (!RenderSceneBuilder::sceneCamera(scene, req.cameraName, &camera)) {
            if (!req.cameraName.empty())
                return "the scene has no camera named \"" + req.cameraName + "\"";
            camera = RenderSceneBuilder::framingCamera(renderer.scene());
        }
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
