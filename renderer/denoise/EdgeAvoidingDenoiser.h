#pragma once
// The built-in denoiser for when OIDN is not installed: the edge-avoiding à-trous wavelet filter
// of Dammertz et al. 2010 ("Edge-Avoiding À-Trous Wavelet Transform for fast Global Illumination
// Filtering"), guided by the albedo and normal AOVs, with the luminance term of SVGF's spatial
// filter (Schied et al. 2017: variance-normalised luminance distance, the variance estimated
// spatially and carried through the passes). No temporal part: each image is filtered on its own.
//
// The filter runs on demodulated irradiance (colour / albedo) and multiplies the albedo back, so
// texture detail, which lives in the albedo, is never averaged; only shading noise is.
#include "DenoiseImage.h"

#include <vector>

namespace lucent {

struct EdgeAvoidingSettings
{
    /// À-trous passes; pass i samples a 5x5 B3-spline kernel at spacing 2^i, so 5 passes reach
    /// 62 pixels from the centre.
    int iterations = 5;
    /// Normal edge stop: weight exp(-|n_p - n_q|^2 / sigma^2). 0.2 halves the weight at about 10
    /// degrees between two unit normals and cuts it to 0.001 at 30.
    float sigmaNormal = 0.2f;
    /// Albedo edge stop: weight exp(-|a_p - a_q|^2 / sigma^2) on albedo in [0,1].
    float sigmaAlbedo = 0.1f;
    /// Luminance edge stop of SVGF: weight exp(-|l_p - l_q| / (sigma * stddev(l_p))).
    bool varianceGuided = true;
    float sigmaLuminance = 4.0f;
    /// The same with the pixels' measured variance (denoise's luminanceVariance), which holds
    /// noise only where the spatial estimate holds the signal's own variation too. Cornell box
    /// 64x64 against 1024 spp, relMSE / RMSE at 64 spp: 0.0097 / 0.133 with 2, 0.0113 / 0.141
    /// with 4 (the spatial estimate: 0.0257 / 0.136).
    float sigmaLuminanceMeasured = 2.0f;
    /// Divide the colour by the albedo before filtering and multiply after.
    bool demodulateAlbedo = true;
    /// Albedo channels below this divide by it instead: a black albedo would otherwise divide by 0,
    /// and a nearly black one blow the irradiance's noise up out of proportion. The same floor is
    /// used to multiply back, so demodulation alone never changes a pixel.
    float albedoFloor = 0.02f;
    /// Pixels whose camera ray hit nothing (albedo and normal both 0) show the environment, which
    /// has no shading noise; by default they keep their colour and never feed surface pixels.
    bool filterBackground = false;
    /// Worker threads over rows; 0: std::thread::hardware_concurrency(). The output does not
    /// depend on the count: every pass reads only the previous pass's buffer.
    int threads = 0;
};

class EdgeAvoidingDenoiser
{
public:
    explicit EdgeAvoidingDenoiser(EdgeAvoidingSettings settings = {});

    const EdgeAvoidingSettings& settings() const { return m_settings; }

    /// Filters colour guided by albedo and normal; either guide may be empty (then it does not
    /// guide, and without albedo there is no demodulation). Inputs are sanitised first (NaN and
    /// infinite colour read as 0), so the result is finite and non-negative. Throws
    /// std::invalid_argument when a non-empty guide's size differs from the colour's.
    /// `luminanceVariance`: per pixel, the variance of its mean luminance from its own samples
    /// (Film::luminanceVarianceImage). Given, it replaces the spatial estimate, which cannot tell
    /// noise from detail and so filters as hard at 1000 samples as at 4; it falls as 1/spp, and
    /// the filter with it. Ignored unless it has one value a pixel.
    DenoiseImage denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal,
                         const std::vector<float>* luminanceVariance = nullptr) const;

private:
    EdgeAvoidingSettings m_settings;
};

} // namespace lucent
