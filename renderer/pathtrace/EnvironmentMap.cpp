#include "EnvironmentMap.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <new>

namespace lucent {

namespace {

/// Solid angle of one texel of row j of a width x height map, in double for the weights.
double texelSolidAngle(int j, int width, int height)
{
    return 2.0 * M_PI / width * (std::cos(M_PI * j / height) - std::cos(M_PI * (j + 1) / height));
}

} // namespace

EnvironmentMap EnvironmentMap::constant(const glm::vec3& radiance)
{
    std::string error;
    return *fromTexels(1, 1, {radiance.x, radiance.y, radiance.z}, error);
}

std::optional<EnvironmentMap> EnvironmentMap::fromTexels(int width, int height, std::vector<float> rgb, std::string& error)
{
    if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide ||
        std::size_t(width) * std::size_t(height) > kMaxTexels) {
        error = "environment map of " + std::to_string(width) + " x " + std::to_string(height) +
                " texels is outside the supported size (at most " + std::to_string(kMaxTexels) + " texels, sides up to " +
                std::to_string(kMaxSide) + ")";
        return std::nullopt;
    }
    const std::size_t texels = std::size_t(width) * std::size_t(height);
    if (rgb.size() != texels * 3) {
        error = "environment map texel data has " + std::to_string(rgb.size()) + " floats, expected " +
                std::to_string(texels * 3);
        return std::nullopt;
    }
    try {
        EnvironmentMap map;
        map.params_.width = width;
        map.params_.height = height;
        // Light cannot be negative or infinite: such texels (broken or clipped files) emit nothing.
        for (float& v : rgb)
            if (!(v >= 0.0f) || !std::isfinite(v))
                v = 0.0f;
        map.table_ = std::move(rgb);
        map.table_.resize(texels * 4 + std::size_t(height), 0.0f);
        map.buildDistribution();
        return map;
    } catch (const std::bad_alloc&) {
        error = "not enough memory for an environment map of " + std::to_string(width) + " x " + std::to_string(height);
        return std::nullopt;
    }
}

std::optional<EnvironmentMap> EnvironmentMap::load(const std::string& path, std::string& error)
{
    const std::string what = "environment map " + path + ": ";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = what + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
        return std::nullopt;
    }
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::string why = OIIO::geterror();
        error = what + (why.empty() ? std::string("not an image OpenImageIO can read") : why);
        return std::nullopt;
    }
    const OIIO::ImageSpec spec = in->spec();
    // The header alone says how large the image is: refuse before allocating anything for it.
    if (spec.width <= 0 || spec.height <= 0 || spec.depth > 1 || spec.nchannels <= 0 || spec.width > kMaxSide ||
        spec.height > kMaxSide || std::size_t(spec.width) * std::size_t(spec.height) > kMaxTexels) {
        error = what + std::to_string(spec.width) + " x " + std::to_string(spec.height) + " x " +
                std::to_string(spec.depth) + " with " + std::to_string(spec.nchannels) +
                " channels is not a supported environment (at most " + std::to_string(kMaxTexels) + " texels)";
        return std::nullopt;
    }
    const std::size_t texels = std::size_t(spec.width) * std::size_t(spec.height);
    std::vector<float> rgb;
    try {
        // Room for the CDFs too, so fromTexels grows the vector in place.
        rgb.reserve(texels * 4 + std::size_t(spec.height));
        rgb.resize(texels * 3);
        bool ok;
        if (spec.nchannels >= 3) {
            ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, rgb.data());
        } else {
            // Grey: read the first channel into the last third, then spread it over RGB.
            float* grey = rgb.data() + texels * 2;
            ok = in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, grey);
            for (std::size_t t = 0; ok && t < texels; ++t) {
                float g = grey[t];
                rgb[t * 3] = rgb[t * 3 + 1] = rgb[t * 3 + 2] = g;
            }
        }
        if (!ok) {
            std::string why = in->geterror();
            error = what + "cannot decode: " + (why.empty() ? std::string("read failed") : why);
            return std::nullopt;
        }
    } catch (const std::bad_alloc&) {
        error = what + "not enough memory for " + std::to_string(spec.width) + " x " + std::to_string(spec.height);
        return std::nullopt;
    }
    in->close();
    auto map = fromTexels(spec.width, spec.height, std::move(rgb), error);
    if (!map)
        error = what + error;
    return map;
}

void EnvironmentMap::buildDistribution()
{
    const int w = params_.width, h = params_.height;
    const std::size_t texels = std::size_t(w) * h;
    float* rgb = table_.data();
    float* marginal = rgb + texels * 3;
    float* conditional = marginal + h;

    constant_ = true;
    for (std::size_t t = 1; t < texels && constant_; ++t)
        constant_ = rgb[t * 3] == rgb[0] && rgb[t * 3 + 1] == rgb[1] && rgb[t * 3 + 2] == rgb[2];

    // Each texel's weight is the mean luminance of the bilinear lookup over the texel, which is
    // the [1 6 1] / 8 filter of the texel luminances in each direction (periodic in u, clamped in
    // v as the lookup is), times the texel's solid angle. Plain texel luminance would leave a
    // dark texel beside a bright one unsampled although the lookup spreads light into it.
    auto luminanceAt = [&](std::size_t t) {
        return double(0.2126f) * rgb[t * 3] + double(0.7152f) * rgb[t * 3 + 1] + double(0.0722f) * rgb[t * 3 + 2];
    };
    auto loadRow = [&](int j, std::vector<double>& row) {
        for (int i = 0; i < w; ++i)
            row[i] = luminanceAt(std::size_t(j) * w + i);
    };
    std::vector<double> above(w), here(w), below(w), column(w), rowTotal(h, 0.0);
    glm::dvec3 mean(0.0);
    loadRow(0, here);
    above = here;
    for (int j = 0; j < h; ++j) {
        loadRow(std::min(j + 1, h - 1), below);
        for (int i = 0; i < w; ++i)
            column[i] = (above[i] + 6.0 * here[i] + below[i]) * 0.125;
        const double omega = texelSolidAngle(j, w, h);
        for (int i = 0; i < w; ++i) {
            const float* t = rgb + (std::size_t(j) * w + i) * 3;
            mean += glm::dvec3(t[0], t[1], t[2]) * (omega / (4.0 * M_PI));
        }
        float* cdf = conditional + std::size_t(j) * w;
        std::vector<double>& sums = above; // the row above is no longer needed
        double run = 0.0;
        for (int i = 0; i < w; ++i) {
            const double left = column[i > 0 ? i - 1 : w - 1], right = column[i + 1 < w ? i + 1 : 0];
            run += (left + 6.0 * column[i] + right) * 0.125 * omega;
            sums[i] = run;
        }
        rowTotal[j] = run;
        // A row without light keeps an all-zero CDF: every texel of it has pdf 0. From the last
        // texel with light on, sums[i] == run, so the row ends at exactly 1.
        for (int i = 0; run > 0.0 && i < w; ++i)
            cdf[i] = float(sums[i] / run);
        above.swap(here);
        here.swap(below);
    }
    mean_ = glm::vec3(mean);
    double total = 0.0;
    for (double r : rowTotal)
        total += r;
    black_ = !(total > 0.0);
    // Summed in the same order as total: the last row with light ends at exactly 1. A black map
    // keeps all-zero CDFs, so the shared functions give pdf 0 everywhere.
    double run = 0.0;
    for (int j = 0; !black_ && j < h; ++j) {
        run += rowTotal[j];
        marginal[j] = float(run / total);
    }
}

void EnvironmentMap::setStrength(float strength)
{
    params_.strength = strength >= 0.0f && std::isfinite(strength) ? strength : 0.0f;
}

void EnvironmentMap::setRotation(float radians)
{
    if (!std::isfinite(radians))
        radians = 0.0f;
    params_.cosRotation = std::cos(radians);
    params_.sinRotation = std::sin(radians);
}

glm::vec3 EnvironmentMap::constantRadiance() const
{
    return glm::vec3(table_[0], table_[1], table_[2]) * params_.strength;
}

glm::vec3 EnvironmentMap::radiance(const glm::vec3& direction) const
{
    return shared::envRadiance(table_.data(), params_, direction);
}

float EnvironmentMap::pdf(const glm::vec3& direction) const
{
    return shared::envPdf(table_.data(), params_, direction);
}

EnvironmentMap::Sample EnvironmentMap::sample(const glm::vec2& u) const
{
    Sample s;
    s.pdf = shared::envSample(table_.data(), params_, u, s.direction, s.radiance);
    return s;
}

} // namespace lucent
