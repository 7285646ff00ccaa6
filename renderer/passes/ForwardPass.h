#pragma once
// Forward PBR shading of the alpha-blended surfaces, back to front over the deferred image in
// GbufferPass's colour target (depth tested against the opaque surfaces, not written): they
// keep the ambient term, since the G-buffer describes the opaque surface behind them.

#include "DeferredLightingPass.h"
#include "GbufferPass.h"
#include "GpuScene.h"
#include "gl/Program.h"

namespace lucent {

class ForwardPass
{
public:
    explicit ForwardPass(const std::filesystem::path& shaderRoot);
    /// Returns draw calls; adds drawn triangles to *triangles.
    int renderBlended(const GpuScene& gpu, const GbufferPass& target, const LightingInputs& in, const DrawFilter& filter,
                      long long* triangles);
    /// Uses `program` (mesh.vert + forward.frag) and gives it the lighting it shades with; shared
    /// with OitPass, which shades the same surfaces into its layers.
    static void useShading(const gl::Program& program, const GpuScene& gpu, const LightingInputs& in);

private:
    gl::Program m_mapped, m_rayTraced;
};

} // namespace lucent
