#include "PfmFile.h"

#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace lucent {

namespace {

constexpr int kMaxDimension = 1 << 16; // far beyond any render; keeps width * height * 12 in range

float fromBytes(const unsigned char* b, bool littleEndian)
{
    const std::uint32_t u = littleEndian
                                ? std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                                      std::uint32_t(b[3]) << 24
                                : std::uint32_t(b[3]) | std::uint32_t(b[2]) << 8 | std::uint32_t(b[1]) << 16 |
                                      std::uint32_t(b[0]) << 24;
    return std::bit_cast<float>(u);
}

void toLittleEndian(float v, unsigned char* b)
{
    const std::uint32_t u = std::bit_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i)
        b[i] = static_cast<unsigned char>(u >> (8 * i));
}

/// Header tokens are separated by whitespace; the data starts after exactly one whitespace byte
/// following the scale.
struct HeaderReader
{
    const std::string& data;
    std::size_t pos = 0;

    std::string token()
    {
        while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos])))
            ++pos;
        const std::size_t start = pos;
        while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos])) && pos - start < 32)
            ++pos;
        return data.substr(start, pos - start);
    }
};

int parseDimension(const std::string& s, const std::string& path)
{
    if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos)
        throw std::runtime_error("PFM " + path + ": bad dimension '" + s + "'");
    const int v = std::stoi(s);
    if (v <= 0 || v > kMaxDimension)
        throw std::runtime_error("PFM " + path + ": dimension out of range");
    return v;
}

} // namespace

void writePfm(const std::string& path, const DenoiseImage& image)
{
    if (image.empty() || !image.consistent())
        throw std::runtime_error("PFM " + path + ": empty or inconsistent image");
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out)
        throw std::runtime_error("PFM " + path + ": cannot open for writing");
    out << "PF\n" << image.width << ' ' << image.height << "\n-1.0\n";
    std::vector<unsigned char> row(std::size_t(image.width) * 12);
    for (int y = image.height - 1; y >= 0; --y) {
        const float* src = &image.rgb[std::size_t(y) * std::size_t(image.width) * 3];
        for (std::size_t i = 0; i < std::size_t(image.width) * 3; ++i)
            toLittleEndian(src[i], &row[i * 4]);
        out.write(reinterpret_cast<const char*>(row.data()), std::streamsize(row.size()));
    }
    out.flush();
    if (!out)
        throw std::runtime_error("PFM " + path + ": write failed");
}

DenoiseImage readPfm(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error("PFM " + path + ": cannot open");
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    HeaderReader h{data};
    const std::string magic = h.token();
    if (magic != "PF" && magic != "Pf")
        throw std::runtime_error("PFM " + path + ": not a PFM file");
    const int channels = magic == "PF" ? 3 : 1;
    const int width = parseDimension(h.token(), path);
    const int height = parseDimension(h.token(), path);
    const std::string scaleText = h.token();
    char* end = nullptr;
    const double scale = std::strtod(scaleText.c_str(), &end);
    if (scaleText.empty() || end != scaleText.c_str() + scaleText.size() || scale == 0.0 || !std::isfinite(scale))
        throw std::runtime_error("PFM " + path + ": bad scale '" + scaleText + "'");
    if (h.pos >= data.size() || !std::isspace(static_cast<unsigned char>(data[h.pos])))
        throw std::runtime_error("PFM " + path + ": truncated header");
    const std::size_t offset = h.pos + 1;
    const std::size_t expected = std::size_t(width) * std::size_t(height) * std::size_t(channels) * 4;
    if (data.size() - offset < expected)
        throw std::runtime_error("PFM " + path + ": truncated pixel data");

    const bool littleEndian = scale < 0.0;
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data()) + offset;
    DenoiseImage image(width, height);
    for (int fileRow = 0; fileRow < height; ++fileRow) {
        const int y = height - 1 - fileRow;
        for (int x = 0; x < width; ++x) {
            const unsigned char* p = bytes + (std::size_t(fileRow) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) * 4;
            float* dst = &image.rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
            for (int c = 0; c < 3; ++c)
                dst[c] = fromBytes(p + 4 * (channels == 3 ? c : 0), littleEndian);
        }
    }
    return image;
}

} // namespace lucent
