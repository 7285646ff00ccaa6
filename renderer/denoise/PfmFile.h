#pragma once
// Portable float maps, the format the oidnDenoise tool reads and writes: a text header
// ("PF" colour or "Pf" grey, "width height", a scale whose sign gives the byte order, negative
// meaning little-endian) followed by raw 32-bit floats with the rows stored bottom-up.
#include "DenoiseImage.h"

#include <string>

namespace lucent {

/// Writes RGB little-endian ("PF", scale -1); throws std::runtime_error when the file cannot be written.
void writePfm(const std::string& path, const DenoiseImage& image);
/// Reads "PF" or "Pf" (grey is copied to all three channels) of either byte order; throws
/// std::runtime_error on a missing, truncated or malformed file.
DenoiseImage readPfm(const std::string& path);

} // namespace lucent
