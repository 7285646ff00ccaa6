#include "ImageDecoder.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <climits>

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

std::shared_ptr<const ImagePixels> decodeImage(const std::uint8_t* bytes, std::size_t size, std::string* error)
{
    if (size > std::size_t(INT_MAX)) {
        *error = "image larger than 2 GiB";
        return nullptr;
    }
    int w = 0, h = 0, comp = 0;
    // Look at the header first: a small file may claim a huge image (a decompression bomb).
    if (!stbi_info_from_memory(bytes, int(size), &w, &h, &comp)) {
        *error = stbi_failure_reason();
        return nullptr;
    }
    if (w > kMaxImageSide || h > kMaxImageSide || std::size_t(w) * std::size_t(h) > kMaxImagePixels) {
        *error = "image of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is larger than Lucent accepts";
        return nullptr;
    }
    stbi_uc* data = stbi_load_from_memory(bytes, int(size), &w, &h, &comp, 4);
    if (!data) {
        *error = stbi_failure_reason();
        return nullptr;
    }
    auto px = std::make_shared<ImagePixels>();
    px->width = w;
    px->height = h;
    px->rgba.assign(data, data + std::size_t(w) * h * 4);
    stbi_image_free(data);
    return px;
}

} // namespace lucent
