#include "MethodRenderer.h"

#include "ImageFile.h"
#include "Renderer.h"
#include "metrics/DisplayImage.h"
#include "bvh/SceneBvh.h"
#include "pathtrace/CpuPathTracer.h"
#include "pathtrace/GpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace lucent {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// The suite's numbers must not depend on whether a machine has OIDN: always the built-in filter.
DenoiserSettings builtInFilter()
{
    DenoiserSettings s;
    s.choice = DenoiserChoice::EdgeAvoiding;
    return s;
}
} // namespace

MethodSpec MethodSpec::vxgi(int grid, bool anisotropic)
{
    MethodSpec m;
    m.kind = Kind::Vxgi;
    m.grid = grid;
    m.anisotropic = anisotropic;
    return m;
}

MethodSpec MethodSpec::pathTrace(int spp, bool gpu)
{
    MethodSpec m;
    m.kind = Kind::PathTrace;
    m.spp = spp;
    m.gpu = gpu;
    return m;
}

MethodSpec MethodSpec::denoised(int spp)
{
    MethodSpec m = pathTrace(spp);
    m.kind = Kind::PathTraceDenoised;
    return m;
}

std::string MethodSpec::label() const
{
    char clamp[48] = "";
    if (clampIndirect > 0.0f)
        std::snprintf(clamp, sizeof clamp, " clamp %g", double(clampIndirect));
    switch (kind) {
    case Kind::Raster:
        return "raster";
    case Kind::Vxgi:
        return "vxgi " + std::to_string(grid) + (anisotropic ? "" : " isotropic");
    case Kind::PathTrace:
        return std::string("pt ") + (gpu ? "gpu " : "") + std::to_string(spp) + " spp" + clamp;
    case Kind::PathTraceDenoised:
        return std::string("pt ") + (gpu ? "gpu " : "") + std::to_string(spp) + " spp" + clamp + " denoised";
    }
    return "?";
}

int MethodImage::nonFinitePixels() const
{
    int n = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
        n += !std::isfinite(rgb[i] + rgb[i + 1] + rgb[i + 2]);
    return n;
}

double MethodImage::luminance(int x, int y) const
{
    const float* p = &rgb[(std::size_t(y) * width + x) * 3];
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

double MethodImage::meanLuminance(int x0, int y0, int x1, int y1) const
{
    if (x1 < 0)
        x1 = width;
    if (y1 < 0)
        y1 = height;
    double sum = 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const double l = luminance(x, y);
            if (std::isfinite(l)) {
                sum += l;
                ++n;
            }
        }
    return n ? sum / n : 0.0;
}

MethodRenderer::MethodRenderer(std::filesystem::path shaderRoot)
    : m_shaderRoot(std::move(shaderRoot)), m_denoiser(builtInFilter())
{
}

MethodRenderer::~MethodRenderer() = default;

MethodImage MethodRenderer::render(const RenderScene& scene, const RenderCamera& camera, const MethodSpec& method,
                                   int width, int height)
{
    const bool raster = method.kind == MethodSpec::Kind::Raster || method.kind == MethodSpec::Kind::Vxgi;
    MethodImage image = raster ? renderRaster(scene, camera, method, width, height)
                               : renderPathTraced(scene, camera, method, width, height);
    if (!m_imageDir.empty())
        writeImage(image, method);
    return image;
}

void MethodRenderer::setImageDirectory(std::filesystem::path dir, std::string prefix)
{
    m_imageDir = std::move(dir);
    m_imagePrefix = std::move(prefix);
    m_imageCount = 0;
}

void MethodRenderer::writeImage(const MethodImage& image, const MethodSpec& method)
{
    const metrics::DisplayImage shown = metrics::displayImage(metrics::ImageView(image.rgb, image.width, image.height, 3));
    std::vector<std::uint8_t> rgba(std::size_t(image.width) * image.height * 4, 255);
    for (int y = 0; y < image.height; ++y) // rows top-down to the bottom-up writeDisplayImage takes
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c)
                rgba[(std::size_t(image.height - 1 - y) * image.width + x) * 4 + c] =
                    std::uint8_t(std::lround(255.0f * shown.rgb[(std::size_t(y) * image.width + x) * 3 + c]));
    std::string name = method.label();
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
            ch = '-';
    char number[16];
    std::snprintf(number, sizeof number, "%03d", m_imageCount++);
    std::filesystem::create_directories(m_imageDir);
    writeDisplayImage((m_imageDir / (m_imagePrefix + "-" + number + "-" + name + ".png")).string(), image.width,
                      image.height, rgba);
}

MethodImage MethodRenderer::renderRaster(const RenderScene& scene, const RenderCamera& camera, const MethodSpec& method,
                                         int width, int height)
{
    if (!m_renderer)
        m_renderer = std::make_unique<Renderer>(m_shaderRoot);
    Renderer& r = *m_renderer;
    // A fresh upload each time: no voxels, shadow maps or history kept from the image before.
    r.updateScene(RenderScene(scene), RenderChangeAll);
    r.settings() = RenderSettings{};
    r.settings().highlightSelection = false;
    r.settings().vxgi = method.kind == MethodSpec::Kind::Vxgi;
    r.settings().voxels.resolution = method.grid;
    r.settings().voxels.anisotropic = method.anisotropic;
    r.restartAccumulation();
    glFinish();
    const auto t = Clock::now();
    // Every frame of VXGI's temporal accumulation, as a still viewport shows it.
    do
        r.render(camera, width, height);
    while (r.needsMoreFrames());
    glFinish();
    MethodImage out{width, height, std::vector<float>(std::size_t(width) * height * 3), secondsSince(t)};
    const std::vector<float> rgba = r.readLinear(); // rows bottom-up
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                out.rgb[(std::size_t(y) * width + x) * 3 + c] = rgba[(std::size_t(height - 1 - y) * width + x) * 4 + c];
    return out;
}

MethodImage MethodRenderer::renderPathTraced(const RenderScene& scene, const RenderCamera& camera,
                                             const MethodSpec& method, int width, int height)
{
    PathTraceSettings settings;
    settings.maxBounces = method.maxBounces;
    settings.seed = method.seed;
    settings.clampIndirect = method.clampIndirect;
    SceneBvhOptions bvhOptions;
    bvhOptions.mergeForCpu = !method.gpu;
    SceneBvh bvh(bvhOptions);
    bvh.build(scene);
    const PathTraceScene pts(scene, bvh, settings);
    MethodImage out{width, height, {}, 0.0};
    Film film(1, 1);
    if (method.gpu) {
        GpuPathTracer tracer(pts, camera, width, height, settings, m_shaderRoot);
        glFinish();
        const auto t = Clock::now();
        for (int i = 0; i < method.spp; ++i)
            tracer.renderPass();
        glFinish();
        out.seconds = secondsSince(t);
        film = tracer.film();
    } else {
        CpuPathTracer tracer(pts, camera, width, height, settings);
        const auto t = Clock::now();
        for (int i = 0; i < method.spp; ++i)
            tracer.renderPass();
        out.seconds = secondsSince(t);
        film = tracer.film();
    }
    out.rgb = film.radianceImage();
    if (method.kind == MethodSpec::Kind::PathTraceDenoised) {
        auto image = [&](std::vector<float> rgb) { return DenoiseImage(width, height, std::move(rgb)); };
        const auto t = Clock::now();
        DenoiseResult r = m_denoiser.denoise(image(out.rgb), image(film.albedoImage()), image(film.normalImage()),
                                             image(film.emissionImage()), film.luminanceVarianceImage());
        out.seconds += secondsSince(t);
        out.rgb = std::move(r.image.rgb);
    }
    return out;
}

} // namespace lucent
