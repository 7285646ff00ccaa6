#pragma once
// Decodes image file bytes into the document's RGBA8 pixels through OpenImageIO (PNG, JPEG, WebP,
// HDR, EXR, TGA, BMP, ... read from memory), and encodes PNG for images without a file of their own.
// Thread-safe: images are decoded on worker threads (see SceneImageDecoding).
#include "document/Scene.h"

#include <memory>
#include <string>

namespace lucent {

/// PNG bytes of RGBA8 pixels (for images that have pixels but no file of their own).
std::shared_ptr<const std::vector<std::uint8_t>> encodePng(const ImagePixels& pixels);

/// Largest image decoded: 16384 on a side and 2^27 pixels (512 MiB as RGBA8); bigger headers
/// are refused before any memory is allocated for them.
constexpr int kMaxImageSide = 16384;
constexpr std::size_t kMaxImagePixels = std::size_t(1) << 27;

/// The OpenImageIO format name for these bytes, from their signature ("png", "jpeg", "webp",
/// "hdr", "openexr", "bmp"), or `hint` (a file extension such as "tga") when they have none.
std::string imageFormat(const std::uint8_t* bytes, std::size_t size, const std::string& hint = {});

/// Returns null with *error set when the bytes are not a readable image or are too large.
/// Alpha stays unassociated (glTF's convention); float images are clamped to [0, 1].
std::shared_ptr<const ImagePixels> decodeImage(const std::uint8_t* bytes, std::size_t size, std::string* error,
                                               const std::string& formatHint = {});

} // namespace lucent
