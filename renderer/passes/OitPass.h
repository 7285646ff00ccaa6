#pragma once
// Order-independent transparency (RenderSettings::oit): the alpha-blended surfaces drawn in any
// order, no CPU sort, into a fixed number of layers per pixel (OIT_LAYERS, a k-buffer), then
// composited front to back over the lit opaque image in GbufferPass's colour target
// (shaders/oit_resolve.comp), where ForwardPass blends them sorted per object otherwise. Right
// per pixel, so surfaces that cross each other, or a large one around a small one, blend in
// the right order everywhere.
//
// Each blended surface is drawn twice with one program (forward.frag with OIT, the same
// shading as ForwardPass): the first draw sorts each pixel's depths into the layers with a
// lock-free atomic insertion chain and counts the fragments (an r32ui image), the second shades
// each fragment once and stores it in its layer. The nearest OIT_LAYERS fragments of a pixel
// are kept exactly; the farther ones (the overflow) are summed into a tail composited behind
// them as one averaged layer: exact where they agree in colour and alpha, otherwise off by at
// most what the kept layers let through times the spread of the tail's colours. Nothing is
// lost and the result depends on no order.
//
// Memory: 72 bytes a pixel of the render size (shared/OitLayers.h), allocated only while OIT is
// on and the scene has blended surfaces, given back otherwise.
#include "DeferredLightingPass.h"
#include "GbufferPass.h"
#include "GpuScene.h"
#include "gl/GlHandle.h"
#include "gl/Program.h"
#include "gl/Texture.h"

#include <filesystem>

namespace lucent {

class OitPass
{
public:
    explicit OitPass(const std::filesystem::path& shaderRoot);
    /// Draws the blended surfaces of `gpu` into the layers, depth tested against the G-buffer's
    /// opaque depth (not written, no colour written). Returns draw calls (two per primitive);
    /// adds the triangles drawn once to *triangles. With no blended surface in the scene it
    /// draws nothing and gives its memory back.
    int gather(const GpuScene& gpu, const GbufferPass& target, const LightingInputs& in, const DrawFilter& filter,
               long long* triangles);
    /// Whether the last gather filled layers that resolve() should composite.
    bool gathered() const { return m_gathered; }
    /// Composites the gathered layers over the G-buffer's colour target.
    void resolve(const GbufferPass& target);
    void release();
    std::size_t gpuBytes() const;
    /// What the layers of a width x height target take.
    static std::size_t bytesFor(int width, int height);
    /// Whether any instance of `scene` draws an alpha-blended primitive.
    static bool hasBlended(const RenderScene& scene);

private:
    void allocate(int width, int height);

    gl::Program m_mapped, m_rayTraced, m_resolve;
    gl::GlHandle<gl::deleteBuffer> m_pixels;  ///< OIT_PIXEL_UINTS a pixel: depth keys, claims, tail
    gl::GlHandle<gl::deleteBuffer> m_colours; ///< OIT_LAYERS half-float RGBA colours a pixel
    gl::Texture m_count;                      ///< r32ui: the pixel's blended fragments this frame
    int m_width = 0, m_height = 0;
    bool m_gathered = false;
};

} // namespace lucent
