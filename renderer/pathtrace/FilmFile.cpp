#include "FilmFile.h"

#include "DisplayTransform.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace lucent {

namespace {

void writeTopDown(const std::string& path, int width, int height, int channels, OIIO::TypeDesc type, const void* data,
                  const std::vector<std::string>& names)
{
    // A temporary name renamed at the end: a failed write never leaves a half file.
    std::string tmp = path + ".partial";
    auto out = OIIO::ImageOutput::create(path);
    if (!out)
        throw std::runtime_error("cannot write " + path + ": unsupported image format");
    OIIO::ImageSpec spec(width, height, channels, type);
    if (!names.empty())
        spec.channelnames = names;
    if (!out->open(tmp, spec))
        throw std::runtime_error("cannot write " + path + ": " + out->geterror());
    bool ok = out->write_image(type, data);
    ok = out->close() && ok;
    if (!ok) {
        std::filesystem::remove(tmp);
        throw std::runtime_error("cannot write " + path + ": " + out->geterror());
    }
    std::filesystem::rename(tmp, path);
}

} // namespace

/// The image to write: `beauty` when it is given and has the film's size, else the radiance.
std::vector<float> beautyOf(const Film& film, const std::vector<float>* beauty)
{
    const std::size_t n = std::size_t(film.width()) * film.height();
    if (beauty && beauty->size() != n * 3)
        throw std::invalid_argument("the image to write does not match the film's size");
    return beauty ? *beauty : film.radianceImage();
}

void writeFilmExr(const std::string& path, const Film& film, bool withAovs, const std::vector<float>* beauty)
{
    const std::size_t n = std::size_t(film.width()) * film.height();
    std::vector<float> rgb = beautyOf(film, beauty);
    if (!withAovs) {
        writeTopDown(path, film.width(), film.height(), 3, OIIO::TypeDesc::FLOAT, rgb.data(), {"R", "G", "B"});
        return;
    }
    std::vector<float> albedo = film.albedoImage(), normal = film.normalImage(), depth = film.depthImage();
    std::vector<float> heat = film.heatImage();
    std::vector<std::string> names = {"R",        "G",        "B",        "albedo.R", "albedo.G",
                                      "albedo.B", "normal.X", "normal.Y", "normal.Z", "depth.Z"};
    if (film.hasHeat())
        names.insert(names.end(), {"heat.nodes", "heat.triangles"});
    const std::size_t noisyAt = names.size();
    std::vector<float> noisy;
    if (beauty) {
        noisy = film.radianceImage();
        names.insert(names.end(), {"noisy.R", "noisy.G", "noisy.B"});
    }
    const std::size_t channels = names.size();
    std::vector<float> all(n * channels);
    for (std::size_t i = 0; i < n; ++i) {
        float* p = &all[i * channels];
        for (int c = 0; c < 3; ++c) {
            p[c] = rgb[i * 3 + c];
            p[3 + c] = albedo[i * 3 + c];
            p[6 + c] = normal[i * 3 + c];
        }
        p[9] = depth[i];
        if (film.hasHeat()) {
            p[10] = heat[i * 2];
            p[11] = heat[i * 2 + 1];
        }
        for (std::size_t c = 0; c < 3 && beauty; ++c)
            p[noisyAt + c] = noisy[i * 3 + c];
    }
    writeTopDown(path, film.width(), film.height(), int(channels), OIIO::TypeDesc::FLOAT, all.data(), names);
}

std::vector<std::uint8_t> tonemapFilm(const Film& film, float exposure, const std::vector<float>* beauty,
                                      Tonemapper tonemapper)
{
    std::vector<float> rgb = beautyOf(film, beauty);
    const std::size_t n = std::size_t(film.width()) * film.height();
    std::vector<std::uint8_t> out(n * 4, 255);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 s = displayColor({rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]}, exposure, tonemapper);
        for (int c = 0; c < 3; ++c)
            out[i * 4 + c] = std::uint8_t(std::clamp(int(std::lround(s[c] * 255.0f)), 0, 255));
    }
    return out;
}

void writeFilmDisplay(const std::string& path, const Film& film, float exposure, const std::vector<float>* beauty,
                      Tonemapper tonemapper)
{
    std::vector<std::uint8_t> rgba = tonemapFilm(film, exposure, beauty, tonemapper);
    writeTopDown(path, film.width(), film.height(), 4, OIIO::TypeDesc::UINT8, rgba.data(), {});
}

} // namespace lucent
