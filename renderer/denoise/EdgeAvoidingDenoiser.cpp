#include "EdgeAvoidingDenoiser.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <thread>

namespace lucent {

namespace {

/// The B3 spline, the à-trous kernel of Dammertz et al.; 5 taps along each axis.
constexpr float kKernel[5] = {1.0f / 16.0f, 1.0f / 4.0f, 3.0f / 8.0f, 1.0f / 4.0f, 1.0f / 16.0f};

float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

float squaredDistance(const glm::vec3& a, const glm::vec3& b)
{
    const glm::vec3 d = a - b;
    return glm::dot(d, d);
}

/// Runs body(rowBegin, rowEnd) on contiguous row ranges, one per worker. Each pass writes only its
/// own rows and reads only the previous buffer, so the split never changes the result.
template<typename Body>
void forRows(int height, int threads, const Body& body)
{
    const int workers = std::clamp(threads, 1, std::max(height, 1));
    if (workers == 1) {
        body(0, height);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(std::size_t(workers - 1));
    for (int i = 1; i < workers; ++i)
        pool.emplace_back([&body, height, workers, i] { body(height * i / workers, height * (i + 1) / workers); });
    body(0, height / workers);
    for (std::thread& t : pool)
        t.join();
}

/// What the edge stops compare, side by side so that one tap reads one cache line.
struct Guide
{
    glm::vec3 normal;
    glm::vec3 albedo;
};

/// Irradiance with its luminance, computed once per pass rather than once per tap.
struct Sample
{
    glm::vec3 irradiance;
    float luminance;
};

/// Per-pixel guides and state of one filtering run, as flat arrays.
struct Planes
{
    int width = 0, height = 0;
    std::vector<Guide> guide;
    std::vector<glm::vec3> factor;  ///< what irradiance is multiplied by to give colour
    std::vector<std::uint8_t> skip; ///< background pixels left alone
    std::vector<Sample> sample;
    std::vector<float> variance;

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
};

std::vector<glm::vec3> toVectors(const DenoiseImage& image)
{
    std::vector<glm::vec3> v(image.pixelCount());
    for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = glm::vec3(image.rgb[i * 3], image.rgb[i * 3 + 1], image.rgb[i * 3 + 2]);
    return v;
}

} // namespace

EdgeAvoidingDenoiser::EdgeAvoidingDenoiser(EdgeAvoidingSettings settings) : m_settings(settings)
{
    m_settings.iterations = std::clamp(m_settings.iterations, 0, 10);
    m_settings.sigmaNormal = std::max(m_settings.sigmaNormal, 1e-4f);
    m_settings.sigmaAlbedo = std::max(m_settings.sigmaAlbedo, 1e-4f);
    m_settings.sigmaLuminance = std::max(m_settings.sigmaLuminance, 1e-4f);
    m_settings.sigmaLuminanceMeasured = std::max(m_settings.sigmaLuminanceMeasured, 1e-4f);
    m_settings.albedoFloor = std::clamp(m_settings.albedoFloor, 1e-4f, 1.0f);
}

DenoiseImage EdgeAvoidingDenoiser::denoise(const DenoiseImage& colourIn, const DenoiseImage& albedoIn,
                                           const DenoiseImage& normalIn, const std::vector<float>* luminanceVariance) const
{
    if (!colourIn.consistent() || (!albedoIn.empty() && (!albedoIn.sameSize(colourIn) || !albedoIn.consistent())) ||
        (!normalIn.empty() && (!normalIn.sameSize(colourIn) || !normalIn.consistent())))
        throw std::invalid_argument("EdgeAvoidingDenoiser: colour, albedo and normal differ in size");
    const DenoiseImage colour = sanitizedColour(colourIn);
    if (colour.empty())
        return colour;
    const EdgeAvoidingSettings& s = m_settings;
    const int threads = s.threads > 0 ? s.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    const bool haveAlbedo = !albedoIn.empty(), haveNormal = !normalIn.empty();

    Planes p;
    p.width = colour.width;
    p.height = colour.height;
    const std::size_t n = colour.pixelCount();
    {
        const std::vector<glm::vec3> albedo = haveAlbedo ? toVectors(sanitizedAlbedo(albedoIn)) : std::vector<glm::vec3>(n, glm::vec3(0.0f));
        const std::vector<glm::vec3> normal = haveNormal ? toVectors(sanitizedNormal(normalIn)) : std::vector<glm::vec3>(n, glm::vec3(0.0f));
        const std::vector<glm::vec3> radiance = toVectors(colour);
        p.guide.resize(n);
        p.factor.assign(n, glm::vec3(1.0f));
        p.skip.assign(n, 0);
        p.sample.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            p.guide[i] = Guide{normal[i], albedo[i]};
            if (haveAlbedo && s.demodulateAlbedo)
                p.factor[i] = glm::max(albedo[i], glm::vec3(s.albedoFloor));
            // Bounded so that no weighted sum below can overflow (luminance squared stays finite in double).
            const glm::vec3 e = glm::min(radiance[i] / p.factor[i], glm::vec3(1e20f));
            p.sample[i] = Sample{e, luminance(e)};
            // Without normals there is no way to tell "no hit" from a black surface.
            if (haveNormal && !s.filterBackground)
                p.skip[i] = glm::dot(normal[i], normal[i]) < 1e-8f && glm::dot(albedo[i], albedo[i]) < 1e-8f;
        }
    }

    const float invNormal = 1.0f / (s.sigmaNormal * s.sigmaNormal);
    const float invAlbedo = 1.0f / (s.sigmaAlbedo * s.sigmaAlbedo);
    const auto geometryExponent = [&](std::size_t a, std::size_t b) {
        const Guide &ga = p.guide[a], &gb = p.guide[b];
        return squaredDistance(ga.normal, gb.normal) * invNormal + squaredDistance(ga.albedo, gb.albedo) * invAlbedo;
    };

    // SVGF's spatial variance estimate for pixels without history: the luminance moments over a
    // 7x7 window, weighted by geometric similarity so that a neighbouring surface's different
    // brightness does not read as noise.
    p.variance.assign(n, 0.0f);
    const bool measured = s.varianceGuided && luminanceVariance && luminanceVariance->size() == n;
    if (measured) {
        // The pixels' own sample variance, brought to the demodulated irradiance the filter
        // works on (its luminance is the colour's over the factor's, near enough).
        for (std::size_t i = 0; i < n; ++i) {
            const float v = (*luminanceVariance)[i];
            const float f = std::max(luminance(p.factor[i]), 1e-4f);
            p.variance[i] = std::isfinite(v) && v > 0.0f ? std::min(v / (f * f), 1e30f) : 0.0f;
        }
    } else if (s.varianceGuided) {
        forRows(p.height, threads, [&](int y0, int y1) {
            for (int y = y0; y < y1; ++y)
                for (int x = 0; x < p.width; ++x) {
                    const std::size_t c = p.index(x, y);
                    if (p.skip[c])
                        continue;
                    double sw = 0.0, m1 = 0.0, m2 = 0.0;
                    for (int qy = std::max(0, y - 3); qy <= std::min(p.height - 1, y + 3); ++qy)
                        for (int qx = std::max(0, x - 3); qx <= std::min(p.width - 1, x + 3); ++qx) {
                            const std::size_t q = p.index(qx, qy);
                            if (p.skip[q])
                                continue;
                            const float w = std::exp(-geometryExponent(c, q));
                            const double l = p.sample[q].luminance;
                            sw += w;
                            m1 += w * l;
                            m2 += w * l * l;
                        }
                    m1 /= sw;
                    m2 /= sw;
                    p.variance[c] = float(std::clamp(m2 - m1 * m1, 0.0, 1e30));
                }
        });
    }

    const float sigmaLuminance = measured ? s.sigmaLuminanceMeasured : s.sigmaLuminance;
    std::vector<Sample> nextSample(n);
    std::vector<float> nextVariance(n), blurredVariance(n);
    for (int pass = 0; pass < s.iterations; ++pass) {
        const int step = 1 << pass;
        if (s.varianceGuided) {
            // The centre's variance is itself noisy; SVGF steadies it with a 3x3 blur first.
            forRows(p.height, threads, [&](int y0, int y1) {
                for (int y = y0; y < y1; ++y)
                    for (int x = 0; x < p.width; ++x) {
                        float sum = 0.0f, sw = 0.0f;
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                const int qx = x + dx, qy = y + dy;
                                if (qx < 0 || qy < 0 || qx >= p.width || qy >= p.height)
                                    continue;
                                const float w = float((2 - std::abs(dx)) * (2 - std::abs(dy)));
                                sum += w * p.variance[p.index(qx, qy)];
                                sw += w;
                            }
                        blurredVariance[p.index(x, y)] = sum / sw;
                    }
            });
        }
        forRows(p.height, threads, [&](int y0, int y1) {
            for (int y = y0; y < y1; ++y)
                for (int x = 0; x < p.width; ++x) {
                    const std::size_t c = p.index(x, y);
                    if (p.skip[c]) {
                        nextSample[c] = p.sample[c];
                        nextVariance[c] = p.variance[c];
                        continue;
                    }
                    const float centreLuminance = p.sample[c].luminance;
                    // A zero variance (a noise-free region) makes any luminance step a hard edge.
                    const float invLuminance =
                        s.varianceGuided ? 1.0f / (sigmaLuminance * std::sqrt(blurredVariance[c]) + 1e-10f) : 0.0f;
                    glm::vec3 sum(0.0f);
                    float sw = 0.0f, sv = 0.0f;
                    for (int j = -2; j <= 2; ++j) {
                        const int qy = y + j * step;
                        if (qy < 0 || qy >= p.height)
                            continue;
                        for (int i = -2; i <= 2; ++i) {
                            const int qx = x + i * step;
                            if (qx < 0 || qx >= p.width)
                                continue;
                            const std::size_t q = p.index(qx, qy);
                            if (p.skip[q])
                                continue;
                            const float e = geometryExponent(c, q) +
                                            std::abs(centreLuminance - p.sample[q].luminance) * invLuminance;
                            // Beyond e = 20 the weight is below 1e-9 of the kernel's: not worth an exp.
                            if (e > 20.0f)
                                continue;
                            const float w = kKernel[i + 2] * kKernel[j + 2] * std::exp(-e);
                            sum += w * p.sample[q].irradiance;
                            sw += w;
                            sv += w * w * p.variance[q];
                        }
                    }
                    // The centre tap has weight 9/64 > 0, so sw never vanishes.
                    const glm::vec3 filtered = sum / sw;
                    nextSample[c] = Sample{filtered, luminance(filtered)};
                    nextVariance[c] = sv / (sw * sw);
                }
        });
        std::swap(p.sample, nextSample);
        std::swap(p.variance, nextVariance);
    }

    DenoiseImage out(p.width, p.height);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 v = p.sample[i].irradiance * p.factor[i];
        out.rgb[i * 3 + 0] = v.x;
        out.rgb[i * 3 + 1] = v.y;
        out.rgb[i * 3 + 2] = v.z;
    }
    return out;
}

} // namespace lucent
