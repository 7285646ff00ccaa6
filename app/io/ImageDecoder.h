#pragma once
// Decodes PNG/JPEG/... bytes (and encodes PNG) into the document's RGBA8 pixels (stb_image; #3 moves decoding to
// OpenImageIO on worker threads).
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

/// Returns null with *error set when the bytes are not a readable image or are too large.
std::shared_ptr<const ImagePixels> decodeImage(const std::uint8_t* bytes, std::size_t size, std::string* error);

} // namespace lucent
