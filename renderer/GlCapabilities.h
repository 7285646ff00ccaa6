#pragma once
// Which optional GL extensions this context has. Every optional path checks here and has a
// fallback; the fallback is what CI (Mesa llvmpipe) runs.
#include <string>

namespace lucent {

struct GlCapabilities
{
    std::string version, renderer, vendor;
    bool khrDebug = false;
    bool bindlessTexture = false;
    bool shaderSubgroup = false;
    bool conservativeRaster = false;
    bool atomicFp16Vector = false;
    bool viewportLayerArray = false;
    bool drawParameters = false;
    bool indirectParameters = false;
    bool meshShader = false;
    bool shadingRateImage = false;
    bool anisotropicFilter = false;
    float maxAnisotropy = 1.0f;
    /// Mesa's CPU rasterizers (llvmpipe, softpipe, swrast): the "GPU" is the CPU, and work that
    /// has a CPU backend of its own (path tracing) is faster there.
    bool softwareRasterizer = false;

    /// Reads the current context (glad must be loaded).
    static GlCapabilities probe();
};

} // namespace lucent
