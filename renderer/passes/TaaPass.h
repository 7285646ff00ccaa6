#pragma once
// Temporal anti-aliasing: each frame's projection is moved by a sub-pixel offset from a
// 16-long Halton (2, 3) sequence (the first offset is none, so a first frame is the plain
// image), and shaders/taa_resolve.comp blends the jittered HDR image into a history
// reprojected by the G-buffer's velocity, clipping the history to the colours around each
// pixel so it cannot ghost. A still view converges to the average of the jittered frames, a
// box-filtered supersampling of each pixel. Runs after the blended surfaces and before bloom;
// two RGBA16F images of the output's size, given back when TAA is turned off.
// With a render scale below 1 it is also the temporal upscaler (shaders/taa_upscale.comp): the
// G-buffer is smaller than the output, the cycle longer (16 / scale^2 offsets, up to 64, so
// that every output pixel sees samples near its centre), and the history, at the output's
// size, is the image.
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
    /// Offsets in the cycle without upscaling; also the frames a still pixel's history counts up to.
    static constexpr int kSequenceLength = 16;
    static constexpr int kMaxSequenceLength = 64;

    explicit TaaPass(const std::filesystem::path& shaderRoot);
    /// Rendered pixels per output pixel along each axis (0 < scale <= 1) from this frame on:
    /// sets the cycle's length; a change starts it over without history.
    void setScale(float scale);
    /// Offsets in the current cycle: what a still view needs drawn to converge.
    int sequenceLength() const { return m_length; }
    /// This frame's sub-pixel offset in (rendered) pixels, each component in [-0.5, 0.5).
    glm::vec2 jitterPixels() const;
    /// The projection's offset for a width x height image: NDC = 2 * pixels / size.
    glm::vec2 jitterNdc(int width, int height) const;
    /// Resolves the G-buffer's colour target: in place when the output (outWidth x outHeight)
    /// has its size, else upscaled into output(). `viewProj` and `prevViewProj` are the
    /// unjittered matrices of this and the last frame (the sky's reprojection). `still`: nothing
    /// moved since the last frame (camera, scene, size), so the history is exact where it lies:
    /// it is averaged with the new frame as it is, neither clipped nor weighted by luma, and a
    /// still view converges to the box-filtered supersampled image (small bright lights keep
    /// their energy). On the first still frame after frames that were not, the history counts
    /// as one frame's worth only, so what the motion left (clipped, blurred) fades out of the
    /// still view's average instead of holding most of it. Moves on to the next offset.
    void resolve(const GbufferPass& gbuffer, const glm::mat4& viewProj, const glm::mat4& prevViewProj, int outWidth,
                 int outHeight, bool still = false);
    /// The last resolve at the output's size (after an upscaling resolve: the image).
    const gl::Texture& output() const { return m_history[m_current]; }
    /// The next frame has no history (a cut, a resize, a video frame that must not depend on the
    /// one before) and starts the sequence again at its first offset.
    void restart();
    void release();
    std::size_t gpuBytes() const { return m_history[0].bytes() + m_history[1].bytes(); }

private:
    gl::Program m_resolve, m_store, m_upscale;
    gl::Texture m_history[2]; ///< resolved images, rgb and frame count; m_current is the newest
    int m_current = 0;
    int m_index = 0; ///< the sequence position of the next frame
    int m_length = kSequenceLength;
    bool m_hasHistory = false;
    bool m_lastStill = false; ///< the last resolve was a still one
};

} // namespace lucent
