#pragma once
// Screen-space reflections (shaders/ssr.comp): glossy pixels march their mirror ray through
// the depth buffer and, where it meets a surface on screen, take the lit image there in place
// of the specular ambient the lighting gave them (the sky, or VXGI's specular cone, which stay
// wherever the ray finds nothing). Runs after the lighting and VXGI, before the blended
// surfaces. The ray marches hierarchically through a nearest-depth pyramid of the depth buffer
// (HiZPass, Nearest), or linearly in 32 steps (kept to compare against). One RGBA16F copy of
// the lit image and the pyramid (R32F with mips), given back when SSR is turned off.
#include "GbufferPass.h"
#include "HiZPass.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <glm/mat4x4.hpp>

#include <filesystem>

namespace lucent {

class SsrPass
{
public:
    explicit SsrPass(const std::filesystem::path& shaderRoot);
    /// `viewProj` as the G-buffer was drawn (jitter included); `coneSpecular`: VXGI's specular
    /// light when VXGI is on, else null (the sky and ground colours are the ambient).
    /// `hierarchical` false: the linear march.
    void render(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::vec3& cameraPos, float maxDistance,
                float maxRoughness, const gl::Texture* coneSpecular, const glm::vec3& skyAmbient,
                const glm::vec3& groundAmbient, bool hierarchical = true);
    void release()
    {
        m_lit = {};
        m_nearest.release();
    }
    std::size_t gpuBytes() const { return m_lit.bytes() + m_nearest.gpuBytes(); }

private:
    gl::Program m_hierarchical, m_linear;
    HiZPass m_nearest;
    gl::Texture m_lit; ///< the lit image before the reflections, which the rays read
};

} // namespace lucent
