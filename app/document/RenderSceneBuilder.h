#pragma once
// Turns the Document's scene graph into the renderer's flat RenderScene, and says which parts
// changed since the last build so the renderer re-uploads only those.

#include "Scene.h"
#include "scene/RenderScene.h"

namespace lucent {

class RenderSceneBuilder
{
public:
    /// Full build.
    static RenderScene build(const Scene& scene);
    /// Rebuilds only the parts of `rs` that `renderChanges` names (RenderChange bits), so a
    /// transform drag re-flattens instances and lights, not the geometry.
    static void refresh(const Scene& scene, RenderScene& rs, unsigned renderChanges);
    /// Maps the Document's ChangeFlags to RenderChange bits.
    static unsigned renderChanges(unsigned documentChanges);
    /// The camera a render uses when none is chosen: the scene's first camera node (by
    /// depth-first order), else a framing of the bounds. `name` picks a camera node by name.
    static bool sceneCamera(const Scene& scene, const std::string& name, RenderCamera* out);
    static RenderCamera framingCamera(const RenderScene& rs, float yfov = 0.8f);

private:
    static void buildGeometry(const Scene& scene, RenderScene& rs);
    static void buildMaterials(const Scene& scene, RenderScene& rs);
    static void buildTextures(const Scene& scene, RenderScene& rs);
    static void buildInstancesAndLights(const Scene& scene, RenderScene& rs);
};

} // namespace lucent
