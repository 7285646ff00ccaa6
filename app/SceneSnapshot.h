#pragma once
// What an editor job hands a child `lucent` process: a copy of the scene as one self-contained
// .glb, optionally with a camera node exactly at the viewport's view, so the child sees what the
// user sees. Shared by VideoExportJob (`lucent video`) and QualityBenchJob (`lucent bench
// quality`), which both take the scene camera to look through by name.

#include "document/Scene.h"
#include "scene/RenderScene.h"

#include <string>

namespace lucent {

class SceneSnapshot
{
public:
    /// A name no node or camera of `scene` has: `base`, else "base 2", "base 3", ... A child
    /// process picks its camera by node or camera name, so the view's must not be taken.
    static std::string freeCameraName(const Scene& scene, const std::string& base = "Viewport view");
    /// Adds a root node named `name` carrying a camera of that name at `view` (its world matrix
    /// is the view's inverse; field of view, planes and projection kept).
    static void addViewCamera(Scene& scene, const RenderCamera& view, const std::string& name);
    /// Writes `scene` as a .glb at `path`: the buffers and every image's bytes (those read from
    /// files beside the scene too) inside, so the child needs nothing but this one file.
    /// Returns the error, empty on success.
    static std::string write(const Scene& scene, const std::string& path);
};

} // namespace lucent
