#include "Denoiser.h"

#include <algorithm>
#include <cmath>

#include <exception>

namespace lucent {

namespace {
const char* const kEdgeAvoiding = "edge-avoiding à-trous filter";
} // namespace

Denoiser::Denoiser(DenoiserSettings settings) : m_settings(std::move(settings)), m_edgeAvoiding(m_settings.edgeAvoiding)
{
    if (m_settings.choice != DenoiserChoice::EdgeAvoiding)
        m_oidn = std::make_unique<OidnDenoiser>(m_settings.oidn);
}

std::string Denoiser::description() const
{
    if (oidnAvailable())
        return m_oidn->description();
    if (m_oidn)
        return std::string(kEdgeAvoiding) + " (" + m_oidn->description() + ")";
    return kEdgeAvoiding;
}

DenoiseResult Denoiser::denoise(const DenoiseImage& colour, const DenoiseImage& albedo, const DenoiseImage& normal,
                                const DenoiseImage& emission, const std::vector<float>& luminanceVariance)
{
    if (emission.empty() || !emission.consistent() || !emission.sameSize(colour) || !colour.consistent())
        return denoise(colour, albedo, normal, luminanceVariance);
    // Only finite, non-negative emission is moved: whatever else the colour holds is the
    // filter's to sanitise as usual.
    auto usable = [](float e) { return std::isfinite(e) && e > 0.0f ? e : 0.0f; };
    DenoiseImage rest = colour;
    for (std::size_t i = 0; i < rest.rgb.size(); ++i)
        rest.rgb[i] = std::max(rest.rgb[i] - usable(emission.rgb[i]), 0.0f);
    // Emission has no sampling noise: the variance is the rest's.
    DenoiseResult result = denoise(rest, albedo, normal, luminanceVariance);
    if (result.image.sameSize(colour) && result.image.rgb.size() == emission.rgb.size())
        for (std::size_t i = 0; i < result.image.rgb.size(); ++i)
            result.image.rgb[i] += usable(emission.rgb[i]);
    return result;
}

DenoiseResult Denoiser::denoise(const DenoiseImage& colourIn, const DenoiseImage& albedoIn, const DenoiseImage& normalIn,
                                const std::vector<float>& luminanceVariance)
{
    DenoiseResult result;
    const auto note = [&result](const std::string& m) { result.message += (result.message.empty() ? "" : "; ") + m; };
    if (!colourIn.consistent()) {
        note("colour buffer does not match its size; nothing denoised");
        result.method = "none";
        return result;
    }
    const auto usable = [&](const DenoiseImage& guide, const char* name) {
        if (guide.empty())
            return true;
        if (guide.sameSize(colourIn) && guide.consistent())
            return true;
        note(std::string(name) + " guide does not match the colour's size; ignored");
        return false;
    };
    const DenoiseImage none;
    const DenoiseImage& albedo = usable(albedoIn, "albedo") ? albedoIn : none;
    const DenoiseImage& normal = usable(normalIn, "normal") ? normalIn : none;

    if (oidnAvailable()) {
        try {
            result.image = m_oidn->denoise(colourIn, albedo, normal);
            result.method = m_oidn->description();
            return result;
        } catch (const std::exception& e) {
            note(std::string(e.what()) + "; used the " + kEdgeAvoiding);
        }
    } else if (m_settings.choice == DenoiserChoice::Oidn) {
        note(m_oidn->description() + "; used the " + kEdgeAvoiding);
    }
    try {
        // The filter ignores a variance that has not one value a pixel.
        result.image = m_edgeAvoiding.denoise(colourIn, albedo, normal, &luminanceVariance);
        result.method = kEdgeAvoiding;
    } catch (const std::exception& e) {
        note(std::string("denoising failed: ") + e.what() + "; image left as it was");
        result.image = sanitizedColour(colourIn);
        result.method = "none";
    }
    return result;
}

} // namespace lucent
