#pragma once
// Volumetric light: a uniform fog marched per pixel from the camera to its surface
// (shaders/volumetric.comp), lit by the sun through its shadow map (light shafts) and by the sky,
// by the point and spot lights (through their shadow cubes where they have them), and
// attenuating what lies behind it. Runs after the blended surfaces, before TAA; needs no memory
// of its own. With shadows off (or no map) the lights light the fog everywhere.
#include "GbufferPass.h"
#include "gl/Program.h"
#include "scene/RenderScene.h"

#include <glm/mat4x4.hpp>

#include <filesystem>

namespace lucent {

class GpuScene;
class ShadowPass;
class ShadowCubePass;

class VolumetricPass
{
public:
    explicit VolumetricPass(const std::filesystem::path& shaderRoot);
    /// `viewProj` as the G-buffer was drawn; `shadow` the sun's map (light `shadowLight`) or null,
    /// `pointShadows` the point and spot lights' cubes or null; `maxDistance` how far the fog
    /// reaches for sky pixels (and at most for any).
    void render(const GbufferPass& gbuffer, const GpuScene& gpu, const glm::mat4& viewProj, const glm::vec3& cameraPos,
                const ShadowPass* shadow, int shadowLight, const ShadowCubePass* pointShadows, float density,
                float anisotropy, float maxDistance);

private:
    gl::Program m_program;
};

} // namespace lucent
