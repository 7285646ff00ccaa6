#pragma once
// Screen-space ambient occlusion: how much of each pixel's hemisphere the depth buffer shows
// closed within a world-space radius (shaders/ssao.comp), blurred across the estimator's 4x4
// noise without crossing depth edges and multiplied into the G-buffer's occlusion channel
// (shaders/ssao_apply.comp). That channel scales only the ambient term of the deferred
// lighting and VXGI's indirect light, so direct light, shadows and emission are untouched.
// Runs after the G-buffer and before lighting; one half-float image of the frame's size, given
// back when SSAO is turned off.
#include "GbufferPass.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <glm/mat4x4.hpp>

#include <filesystem>

namespace lucent {

class SsaoPass
{
public:
    explicit SsaoPass(const std::filesystem::path& shaderRoot);
    /// `viewProj` and `cameraPos` as the G-buffer was drawn with; `radius` in world units.
    void render(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::vec3& cameraPos, float radius,
                float intensity);
    void release() { m_rawAo = {}; }
    std::size_t gpuBytes() const { return m_rawAo.bytes(); }

private:
    gl::Program m_estimate, m_apply;
    gl::Texture m_rawAo; ///< R16F, the frame's size: the estimate before the blur
};

} // namespace lucent
