#pragma once
// Temporal anti-aliasing: each frame's projection is moved by a sub-pixel offset from a
// 16-long Halton (2, 3) sequence (the first offset is none, so a first frame is the plain
// image), and shaders/taa_resolve.comp blends the jittered HDR image into a history
// reprojected by the G-buffer's velocity, clipping the history to the colours around each
// pixel so it cannot ghost. A still view converges to the average of the jittered frames, a
// box-filtered supersampling of each pixel. Runs after the blended surfaces and before bloom;
// two RGBA16F images of the frame's size, given back when TAA is turned off.
#include "GbufferPass.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <filesystem>

namespace lucent {

class TaaPass
{
public:
    /// Offsets in the cycle; also the frames a still pixel's history counts up to.
    static constexpr int kSequenceLength = 16;

    explicit TaaPass(const std::filesystem::path& shaderRoot);
    /// This frame's sub-pixel offset in pixels, each component in [-0.5, 0.5).
    glm::vec2 jitterPixels() const;
    /// The projection's offset for a width x height image: NDC = 2 * pixels / size.
    glm::vec2 jitterNdc(int width, int height) const;
    /// Resolves the G-buffer's colour target in place. `viewProj` and `prevViewProj` are the
    /// unjittered matrices of this and the last frame (the sky's reprojection). Moves on to
    /// the next offset.
    void resolve(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::mat4& prevViewProj);
    /// The next frame has no history (a cut, a resize, a video frame that must not depend on the
    /// one before) and starts the sequence again at its first offset.
    void restart();
    void release();
    std::size_t gpuBytes() const { return m_history[0].bytes() + m_history[1].bytes(); }

private:
    gl::Program m_resolve, m_store;
    gl::Texture m_history[2]; ///< resolved images, rgb and frame count; m_current is the newest
    int m_current = 0;
    int m_index = 0; ///< the sequence position of the next frame
    bool m_hasHistory = false;
};

} // namespace lucent
