#pragma once
// Writes rendered frames through OpenImageIO. GL rows come bottom-up; files are top-down.
#include <cstdint>
#include <string>
#include <vector>

namespace lucent {

/// Writes RGBA8 (bottom-up rows) as PNG/JPEG/... by extension; throws std::runtime_error.
void writeDisplayImage(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);
/// Writes linear RGBA float (bottom-up rows) as an EXR with float RGB channels.
void writeLinearImage(const std::string& path, int width, int height, const std::vector<float>& rgba);
/// Reads any OIIO image into float RGBA (top-down rows); throws on failure.
std::vector<float> readImageRgba(const std::string& path, int* width, int* height);

} // namespace lucent
