#pragma once
// One image of a RenderScene by any of Lucent's methods, as the stability suite compares them:
// the raster path (direct light and the sky ambient), VXGI, path tracing on either backend and
// path tracing denoised. Images are linear RGB, rows top-down, whatever made them.

#include "RenderSettings.h"
#include "denoise/Denoiser.h"
#include "scene/RenderScene.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace lucent {

class Renderer;

struct MethodSpec
{
    enum class Kind { Raster, Vxgi, PathTrace, PathTraceDenoised };
    Kind kind = Kind::Raster;
    int grid = 64;            ///< VXGI: voxels per axis
    bool anisotropic = true;  ///< VXGI: six directional mip chains (false: one averaged chain)
    int spp = 16;             ///< path tracing
    bool gpu = false;         ///< path tracing on the GL wavefront instead of the CPU
    float clampIndirect = 0.0f; ///< path tracing's firefly clamp (0: off, unbiased)
    std::uint32_t seed = 0;
    int maxBounces = 8;

    static MethodSpec raster() { return {}; }
    static MethodSpec vxgi(int grid, bool anisotropic = true);
    static MethodSpec pathTrace(int spp, bool gpu = false);
    static MethodSpec denoised(int spp);
    /// "raster", "vxgi 64", "vxgi 64 isotropic", "pt 16 spp", "pt gpu 16 spp", "pt 16 spp clamp 10",
    /// "pt 16 spp denoised".
    std::string label() const;
};

struct MethodImage
{
    int width = 0, height = 0;
    std::vector<float> rgb; ///< linear, rows top-down
    double seconds = 0.0;   ///< the render alone (GPU finished)
    /// Pixels with a NaN or infinite channel.
    int nonFinitePixels() const;
    /// Mean of the luminance over the pixels in x0..x1, y0..y1 (exclusive ends; the whole image
    /// by default), non-finite pixels left out.
    double meanLuminance(int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) const;
    double luminance(int x, int y) const;
};

/// Needs a current GL 4.5 context (EglContext) for every method but CPU path tracing.
class MethodRenderer
{
public:
    explicit MethodRenderer(std::filesystem::path shaderRoot);
    ~MethodRenderer();
    MethodImage render(const RenderScene& scene, const RenderCamera& camera, const MethodSpec& method, int width,
                       int height);
    /// Where every image rendered from now on is also written, as the PNG Lucent would show
    /// (`<dir>/<prefix>-<NNN>-<method>.png`); an empty dir: nowhere.
    void setImageDirectory(std::filesystem::path dir, std::string prefix);
    /// What the denoised images are denoised with.
    std::string denoiserDescription() const { return m_denoiser.description(); }

private:
    MethodImage renderRaster(const RenderScene& scene, const RenderCamera& camera, const MethodSpec& method, int width,
                             int height);
    MethodImage renderPathTraced(const RenderScene& scene, const RenderCamera& camera, const MethodSpec& method,
                                 int width, int height);

    void writeImage(const MethodImage& image, const MethodSpec& method);

    std::filesystem::path m_shaderRoot;
    std::filesystem::path m_imageDir;
    std::string m_imagePrefix;
    int m_imageCount = 0;
    std::unique_ptr<Renderer> m_renderer;
    Denoiser m_denoiser;
};

} // namespace lucent
