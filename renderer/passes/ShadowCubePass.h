#pragma once
// Point and spot light shadows: a depth cube per light (up to kMaxLights, the first in the
// scene's order) in one cube-map array of as many cubes as there are such lights, depth = distance to the light / its far distance. With
// ARB_shader_viewport_layer_array the six faces are one instanced draw of the scene per light
// (the vertex shader picks the layer); without it, the fallback draws the scene once per face.
// Lookups in shadow.glsl compare the distance on a cube-array shadow sampler.

#include "GpuScene.h"
#include "gl/GlHandle.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <filesystem>

namespace lucent {

class ShadowCubePass
{
public:
    static constexpr int kMaxLights = 4;
    /// The texture unit shadow.glsl reads the cubes from.
    static constexpr GLuint kUnit = 14;

    /// `layered`: the GPU has ARB_shader_viewport_layer_array (GlCapabilities).
    ShadowCubePass(const std::filesystem::path& shaderRoot, bool layered);
    bool layered() const { return m_layered; }
    /// Forces the face-by-face fallback (tests compare the two paths).
    void setLayered(bool on) { m_layered = on && m_layeredProgram.id() != 0; }

    /// Renders the cubes for the scene's first point and spot lights. Returns draw calls.
    int render(const GpuScene& gpu, int size);
    /// Sets shadow.glsl's point-shadow uniforms on `program` (in use) and binds the cubes; a null
    /// pass sets none (uPointShadowCount 0).
    static void bindLookup(const ShadowCubePass* pass, const gl::Program& program);

    int lightCount() const { return m_count; }
    int lightIndex(int k) const { return m_lights[k]; } ///< index into RenderScene::lights
    float farDistance(int k) const { return m_far[k]; }
    const gl::Texture& cubes() const { return m_cubes; }
    /// Bytes of the cube-map array: one cube per shadowed light of the last render().
    std::size_t gpuBytes() const { return m_cubes.bytes(); }
    /// Gives the cubes back (shadows off); render() allocates them again.
    void release()
    {
        m_cubes = gl::Texture();
        m_allocated = 0;
        m_count = 0;
    }

private:
    gl::Program m_program;
    gl::Program m_layeredProgram; ///< empty without the extension
    bool m_layered = false;
    gl::Texture m_cubes;
    gl::GlHandle<gl::deleteFramebuffer> m_fb;
    int m_size = 0;
    int m_count = 0;
    int m_allocated = 0; ///< cubes in m_cubes
    int m_lights[kMaxLights] = {-1, -1, -1, -1};
    float m_far[kMaxLights] = {1, 1, 1, 1};
};

} // namespace lucent
