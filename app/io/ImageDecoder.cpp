#include "ImageDecoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace lucent {

std::shared_ptr<const std::vector<std::uint8_t>> encodePng(const ImagePixels& px)
{
    auto encoded = std::make_shared<std::vector<std::uint8_t>>();
    stbi_write_png_to_func(
        [](void* ctx, void* data, int size) {
            auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
            auto* b = static_cast<std::uint8_t*>(data);
            out->insert(out->end(), b, b + size);
        },
        encoded.get(), px.width, px.height, 4, px.rgba.data(), px.width * 4);
    return encoded;
}

std::string imageFormat(const std::uint8_t* b, std::size_t n, const std::string& hint)
{
    auto starts = [&](const char* magic, std::size_t len, std::size_t at = 0) {
        return n >= at + len && std::memcmp(b + at, magic, len) == 0;
    };
    if (starts("\x89PNG", 4))
        return "png";
    if (starts("\xFF\xD8\xFF", 3))
        return "jpeg";
    if (starts("RIFF", 4) && starts("WEBP", 4, 8))
        return "webp";
    if (starts("#?RADIANCE", 10) || starts("#?RGBE", 6))
        return "hdr";
    if (starts("\x76\x2F\x31\x01", 4))
        return "openexr";
    if (starts("BM", 2))
        return "bmp";
    std::string h = hint;
    std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (!h.empty() && h[0] == '.')
        h.erase(0, 1);
    return h == "jpg" ? "jpeg" : h == "exr" ? "openexr" : h == "tga" ? "targa" : h;
}

std::shared_ptr<const ImagePixels> decodeImage(const std::uint8_t* bytes, std::size_t size, std::string* error,
                                               const std::string& formatHint)
{
    const std::string format = imageFormat(bytes, size, formatHint);
    if (format.empty()) {
        *error = "unknown image format";
        return nullptr;
    }
    auto in = OIIO::ImageInput::create(format);
    if (!in || !in->supports("ioproxy")) {
        *error = "no reader for " + format + " images";
        return nullptr;
    }
    OIIO::Filesystem::IOMemReader memory(bytes, size);
    in->set_ioproxy(&memory);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // glTF colour is not premultiplied
    OIIO::ImageSpec spec;
    if (!in->open("memory." + format, spec, config)) {
        *error = in->geterror();
        if (error->empty())
            *error = "not a readable " + format + " image";
        return nullptr;
    }
    // The header alone: a small file may claim a huge image (a decompression bomb).
    const int w = spec.width, h = spec.height, channels = spec.nchannels;
    if (w <= 0 || h <= 0 || channels <= 0 || w > kMaxImageSide || h > kMaxImageSide ||
        std::size_t(w) * std::size_t(h) > kMaxImagePixels) {
        *error = "image of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is larger than Lucent accepts";
        return nullptr;
    }
    // Read straight into the RGBA buffer and widen in place, back to front (each pixel moves to
    // an offset at or after its own): no second full-size copy of the image.
    const int kept = std::min(channels, 4);
    const std::size_t count = std::size_t(w) * std::size_t(h);
    auto px = std::make_shared<ImagePixels>();
    px->width = w;
    px->height = h;
    px->rgba.resize(count * 4);
    std::uint8_t* rgba = px->rgba.data();
    // Native 8-bit data is asked for as UNKNOWN ("as stored"): OpenImageIO 2.4 sends any named
    // format through a conversion buffer of up to 64 MiB, a second copy of a 4K texture.
    const bool native8 = spec.format == OIIO::TypeDesc::UINT8 && spec.channelformats.empty();
    if (!in->read_image(0, 0, 0, kept, native8 ? OIIO::TypeDesc(OIIO::TypeDesc::UNKNOWN) : OIIO::TypeDesc::UINT8, rgba)) {
        *error = in->geterror();
        if (error->empty())
            *error = "the " + format + " image data is damaged";
        return nullptr;
    }
    in->close();
    if (kept < 4) {
        for (std::size_t i = count; i-- > 0;) {
            const std::uint8_t* s = rgba + i * std::size_t(kept);
            std::uint8_t* d = rgba + i * 4;
            const std::uint8_t r = s[0], g = kept == 3 ? s[1] : s[0], b = kept == 3 ? s[2] : s[0];
            const std::uint8_t a = kept == 2 ? s[1] : 255;
            d[0] = r, d[1] = g, d[2] = b, d[3] = a;
        }
    }
    return px;
}

} // namespace lucent
