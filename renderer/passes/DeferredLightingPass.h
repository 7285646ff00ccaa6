#pragma once
// The deferred renderer's lighting: a compute pass over GbufferPass's attachments that writes
// the lit HDR image (direct light with shadow maps or ray-traced shadows, the ambient term when
// VXGI is off, emission).

#include "GbufferPass.h"
#include "GpuScene.h"
#include "ShadowPass.h"
#include "gl/Program.h"

#include <filesystem>
#include <optional>

namespace lucent {

class GpuSceneBvh;
class ShadowCubePass;

struct LightingInputs
{
    glm::mat4 viewProj{1.0f};
    glm::vec3 cameraPos{0.0f};
    const ShadowPass* shadow = nullptr; ///< the directional light's map, or null
    int shadowLight = -1;
    const ShadowCubePass* pointShadows = nullptr;
    /// Set: shadow rays through this BVH instead of the shadow maps, for every light.
    const GpuSceneBvh* shadowBvh = nullptr;
    float sceneRadius = 1.0f; ///< how far a shadow ray towards a directional light goes (x4)
    bool ambient = true;      ///< false: VXGI adds indirect light afterwards
    float textureLodBias = 0.0f; ///< material textures' mip bias (the upscaler's log2 scale)
    /// The ambient term's sky colour (the atmosphere's, AtmospherePass::ambientSky); unset:
    /// the scene's RenderScene::skyAmbient.
    std::optional<glm::vec3> skyAmbient;
};

class DeferredLightingPass
{
public:
    explicit DeferredLightingPass(const std::filesystem::path& shaderRoot);
    void render(const GbufferPass& gbuffer, const GpuScene& gpu, const LightingInputs& in) const;

    /// Sets direct_light.glsl's shadow uniforms on `program` (in use): the shadow maps, or the
    /// BVH's buffers at bindings 2-5 and the ray length.
    static void bindShadows(const gl::Program& program, const LightingInputs& in);

private:
    gl::Program m_mapped, m_rayTraced;
};

} // namespace lucent
