#include "Film.h"

#include <algorithm>
#include <stdexcept>

namespace lucent {

Film::Film(int width, int height, bool heat) : width_(width), height_(height)
{
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("film size must be positive");
    clear();
    if (heat)
        heat_.assign(std::size_t(width_) * height_, glm::vec2(0.0f));
}

void Film::clear()
{
    std::size_t n = std::size_t(width_) * height_;
    samples_ = 0;
    radiance_.assign(n, glm::vec3(0.0f));
    albedo_.assign(n, glm::vec3(0.0f));
    normal_.assign(n, glm::vec3(0.0f));
    emission_.assign(n, glm::vec3(0.0f));
    depth_.assign(n, 0.0f);
    luminanceSquares_.assign(n, 0.0f);
    if (!heat_.empty())
        heat_.assign(n, glm::vec2(0.0f));
}

std::size_t Film::bytes() const
{
    return (radiance_.capacity() + albedo_.capacity() + normal_.capacity() + emission_.capacity()) * sizeof(glm::vec3) +
           (depth_.capacity() + luminanceSquares_.capacity()) * sizeof(float) + heat_.capacity() * sizeof(glm::vec2);
}

glm::vec3 Film::radiance(int x, int y) const
{
    return samples_ ? radiance_[std::size_t(y) * width_ + x] / float(samples_) : glm::vec3(0.0f);
}

std::vector<float> Film::mean(const std::vector<glm::vec3>& sums, bool normalise) const
{
    std::vector<float> out(sums.size() * 3, 0.0f);
    if (!samples_)
        return out;
    float inv = 1.0f / float(samples_);
    for (std::size_t i = 0; i < sums.size(); ++i) {
        glm::vec3 v = sums[i] * inv;
        // Averaged normals of a pixel's samples are shorter than 1 at edges: the denoiser wants
        // directions.
        if (normalise && glm::dot(v, v) > 1e-12f)
            v = glm::normalize(v);
        out[i * 3] = v.x;
        out[i * 3 + 1] = v.y;
        out[i * 3 + 2] = v.z;
    }
    return out;
}

std::vector<float> Film::radianceImage() const { return mean(radiance_, false); }
std::vector<float> Film::albedoImage() const { return mean(albedo_, false); }

std::vector<float> Film::emissionImage() const { return mean(emission_, false); }
std::vector<float> Film::normalImage() const { return mean(normal_, true); }

std::vector<float> Film::depthImage() const
{
    std::vector<float> out(depth_.size(), 0.0f);
    if (samples_)
        for (std::size_t i = 0; i < depth_.size(); ++i)
            out[i] = depth_[i] / float(samples_);
    return out;
}

std::vector<float> Film::luminanceVarianceImage() const
{
    if (samples_ < kMinVarianceSamples)
        return {};
    std::vector<float> out(luminanceSquares_.size());
    const double n = double(samples_);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double mean = double(shared::luminance(radiance_[i])) / n;
        const double sampleVariance = std::max(double(luminanceSquares_[i]) / n - mean * mean, 0.0) * n / (n - 1.0);
        out[i] = float(sampleVariance / n);
    }
    return out;
}

std::vector<float> Film::heatImage() const
{
    std::vector<float> out(heat_.size() * 2, 0.0f);
    if (samples_)
        for (std::size_t i = 0; i < heat_.size(); ++i) {
            out[i * 2] = heat_[i].x / float(samples_);
            out[i * 2 + 1] = heat_[i].y / float(samples_);
        }
    return out;
}

} // namespace lucent
