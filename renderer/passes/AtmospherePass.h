#pragma once
// An atmospheric scattering sky in place of the flat sky colour: single scattering by air and
// haze (shaders/atmosphere_lut.comp, Nishita's model with Earth's coefficients) lit by the
// scene's first directional light (or a sun 30 degrees up when it has none), tabulated over
// view directions at 128 x 64 and looked up by every pixel the G-buffer left empty
// (shaders/atmosphere_sky.comp). The table is computed again only when the sun changes. The
// same sky (scene/AtmosphereSky, on the CPU) gives the ambient term and VXGI's escaping cones
// their sky colour, and is the path tracer's environment while the atmosphere is on.
#include "GbufferPass.h"
#include "gl/Program.h"
#include "gl/Texture.h"
#include "scene/RenderScene.h"

#include <glm/mat4x4.hpp>

#include <filesystem>

namespace lucent {

class AtmospherePass
{
public:
    static constexpr int kLutWidth = 128, kLutHeight = 64;

    explicit AtmospherePass(const std::filesystem::path& shaderRoot);
    /// Writes the sky into the G-buffer's colour target where nothing was drawn.
    void render(const GbufferPass& gbuffer, const RenderScene& scene, const glm::mat4& viewProj, const glm::vec3& cameraPos);
    /// The flat sky colour of the same irradiance on an upward-facing surface
    /// (AtmosphereSky::ambientSky), computed again only when the sun changes.
    glm::vec3 ambientSky(const RenderScene& scene);
    void release() { m_lut = {}; }
    std::size_t gpuBytes() const { return m_lut.bytes(); }

private:
    gl::Program m_lutProgram, m_skyProgram;
    gl::Texture m_lut;
    glm::vec3 m_lutSun{0.0f}, m_lutIrradiance{-1.0f}; ///< what the table was computed for
    glm::vec3 m_ambient{0.0f}, m_ambientSun{0.0f}, m_ambientIrradiance{-1.0f};
};

} // namespace lucent
