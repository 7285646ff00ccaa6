#pragma once
// A depth pyramid (shaders/hiz_build.comp): level 0 is a copy of a depth buffer, and each texel
// of a coarser level holds the farthest (Farthest: occlusion culling, "is everything under this
// square at least this far?") or the nearest (Nearest: hierarchical screen-space reflections,
// "can a ray this far pass over everything under this square?") depth of the texels it covers,
// so one texel read answers for the whole square. The levels
// are GL's own floor-halved sizes; where a level has an odd width or height, the coarser
// level's last texel also takes the row or column left over, so every pixel is covered by
// exactly one texel of each level: min(p >> level, size - 1). One R32F texture with its mips,
// the depth buffer's size, given back when its user is off.
#include "gl/Program.h"
#include "gl/Texture.h"

#include <filesystem>

namespace lucent {

class HiZPass
{
public:
    enum class Reduction { Farthest, Nearest };
    explicit HiZPass(const std::filesystem::path& shaderRoot, Reduction reduction = Reduction::Farthest);
    /// Builds the pyramid from `depth` (a depth texture; window depth, 0 near .. 1 far).
    void build(const gl::Texture& depth);
    /// Binds the pyramid to texture unit `unit` (the cull reads it with texel fetches).
    void bind(GLuint unit) const { m_pyramid.bind(unit); }
    const gl::Texture& pyramid() const { return m_pyramid; }
    void release() { m_pyramid = {}; }
    std::size_t gpuBytes() const { return m_pyramid.bytes(); }

private:
    gl::Program m_program;
    gl::Texture m_pyramid;
};

} // namespace lucent
