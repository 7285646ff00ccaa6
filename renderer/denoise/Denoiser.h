#pragma once
// The one denoiser the rest of Lucent calls: OIDN when it is installed (library or tool), the
// built-in edge-avoiding filter otherwise, and the built-in filter again whenever an OIDN call
// fails, so that a denoise request always returns an image and never takes the program down.
#include "EdgeAvoidingDenoiser.h"
#include "OidnDenoiser.h"

#include <memory>
#include <string>

namespace lucent {

enum class DenoiserChoice
{
    Automatic,   ///< OIDN if found, else the edge-avoiding filter
    Oidn,        ///< the same, but saying so when OIDN is missing
    EdgeAvoiding ///< never look for OIDN
};

struct DenoiserSettings
{
    DenoiserChoice choice = DenoiserChoice::Automatic;
    OidnOptions oidn;
    EdgeAvoidingSettings edgeAvoiding;
};

struct DenoiseResult
{
    DenoiseImage image;
    std::string method;  ///< what produced the image
    std::string message; ///< empty, or why the preferred method was not used (an OIDN error, dropped guides)
};

class Denoiser
{
public:
    explicit Denoiser(DenoiserSettings settings = {});

    /// Whether OIDN is found and will be tried first.
    bool oidnAvailable() const { return m_oidn && m_oidn->available(); }
    /// What denoise() will use, e.g. "OIDN library libOpenImageDenoise.so.2 (OIDN 2.3.0, buffers)"
    /// or "edge-avoiding à-trous filter (OIDN unavailable: ...)".
    std::string description() const;

    /// Never throws for bad input: guides of the wrong size are dropped (with a message), NaN/inf
    /// colour is sanitised, and an OIDN failure falls back to the edge-avoiding filter.
    /// `luminanceVariance` (Film::luminanceVarianceImage, one float a pixel; empty or mis-sized:
    /// unused) tells the built-in filter how noisy each pixel still is, so that it filters less
    /// as samples add up; OIDN does not take it.
    DenoiseResult denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal,
                          const std::vector<float>& luminanceVariance = {});
    /// The same, with the directly seen emission within `colour` (Film::emissionImage) taken out
    /// before filtering and added back after: it has no sampling noise, and filtered with the rest
    /// a light would bleed into the surface beside it (the Cornell box's ceiling light, same
    /// albedo and normal as the ceiling, did). An empty or mis-sized `emission` is ignored.
    DenoiseResult denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal,
                          const DenoiseImage& emission, const std::vector<float>& luminanceVariance = {});

private:
    DenoiserSettings m_settings;
    std::unique_ptr<OidnDenoiser> m_oidn;
    EdgeAvoidingDenoiser m_edgeAvoiding;
};

} // namespace lucent
