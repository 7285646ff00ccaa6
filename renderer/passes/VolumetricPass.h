#pragma once
// Volumetric light: a uniform fog marched per pixel from the camera to its surface
// (shaders/volumetric.comp), lit by the sun through its shadow map (light shafts) and by the sky,
// and attenuating what lies behind it. Runs after the blended surfaces, before TAA; needs no
// memory of its own. With shadows off (or no map) the sun lights the fog everywhere.
#include "GbufferPass.h"
#include "gl/Program.h"
#include "scene/RenderScene.h"

#include <glm/mat4x4.hpp>

#include <filesystem>

namespace lucent {

class ShadowPass;

class VolumetricPass
{
public:
    explicit VolumetricPass(const std::filesystem::path& shaderRoot);
    /// `viewProj` as the G-buffer was drawn; `shadow` the sun's map (light `shadowLight`) or null;
    /// `maxDistance` how far the fog reaches for sky pixels (and at most for any).
    void render(const GbufferPass& gbuffer, const RenderScene& scene, const glm::mat4& viewProj, const glm::vec3& cameraPos,
                const ShadowPass* shadow, int shadowLight, float density, float anisotropy, float maxDistance);

private:
    gl::Program m_program;
};

} // namespace lucent
