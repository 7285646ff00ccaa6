#pragma once
// Bloom in the manner of Jimenez's "Next Generation Post Processing in Call of Duty: Advanced
// Warfare" (SIGGRAPH 2014): the HDR image is taken down a chain of half-size images by a 13-tap
// filter (its first step thresholded and Karis-averaged, so one firefly does not become a
// blotch), then back up, each level adding a 3x3 tent-filtered copy of the one below. The
// tonemap pass adds the top of the chain to the image. The chain follows the image's size and
// is given back when bloom is turned off.
#include "gl/Program.h"
#include "gl/Texture.h"

#include <filesystem>
#include <vector>

namespace lucent {

class BloomPass
{
public:
    /// Half-size steps at most; the smallest level is at least 2 pixels a side.
    static constexpr int kMaxLevels = 6;

    explicit BloomPass(const std::filesystem::path& shaderRoot);
    /// Fills the chain from `hdr` (linear radiance): light above `threshold` blooms, with a soft
    /// knee of half the threshold.
    void render(const gl::Texture& hdr, float threshold);
    /// The bloom to add, at half the image's size; valid after render().
    const gl::Texture& result() const { return m_levels.front(); }
    int levelCount() const { return int(m_levels.size()); }
    void release() { m_levels.clear(); }
    std::size_t gpuBytes() const;

private:
    void allocate(int width, int height);

    gl::Program m_down, m_up;
    std::vector<gl::Texture> m_levels;
    int m_width = 0, m_height = 0; ///< of the image the chain was made for
};

} // namespace lucent
