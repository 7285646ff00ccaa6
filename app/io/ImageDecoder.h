#pragma once
// Decodes PNG/JPEG/... bytes (and encodes PNG) into the document's RGBA8 pixels (stb_image; #3 moves decoding to
// OpenImageIO on worker threads).
#include "document/Scene.h"

#include <memory>
#include <string>

namespace lucent {

/// PNG bytes of RGBA8 pixels (for images that have pixels but no file of their own).
std::shared_ptr<const std::vector<std::uint8_t>> encodePng(const ImagePixels& pixels);

/// Returns null with *error set when the bytes are not a readable image.
std::shared_ptr<const ImagePixels> decodeImage(const std::uint8_t* bytes, std::size_t size, std::string* error);

} // namespace lucent
