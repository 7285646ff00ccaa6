#include "GlbContainer.h"

#include <cstdint>
#include <cstring>

namespace lucent {

namespace {
constexpr std::uint32_t kJsonChunk = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;  // "BIN\0"

std::uint32_t readU32(const unsigned char* p)
{
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

void appendU32(std::vector<unsigned char>* out, std::uint32_t v)
{
    for (int i = 0; i < 4; ++i)
        out->push_back(static_cast<unsigned char>(v >> (8 * i)));
}
} // namespace

bool GlbContainer::parse(const std::vector<unsigned char>& bytes, std::string* error)
{
    if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) {
        *error = "not a GLB container";
        return false;
    }
    const std::size_t total = readU32(&bytes[8]);
    if (total > bytes.size()) {
        *error = "GLB header length " + std::to_string(total) + " exceeds the file size " + std::to_string(bytes.size());
        return false;
    }
    if (total < 20) { // "total - 20" below would wrap around and let any JSON length through
        *error = "GLB header length " + std::to_string(total) + " is shorter than the GLB header";
        return false;
    }
    const std::size_t jsonLength = readU32(&bytes[12]);
    if (readU32(&bytes[16]) != kJsonChunk || jsonLength > total - 20) {
        *error = "GLB JSON chunk is missing or longer than the file";
        return false;
    }
    m_json.assign(reinterpret_cast<const char*>(&bytes[20]), jsonLength);
    const std::size_t binHeader = 20 + jsonLength;
    m_hasBin = binHeader + 8 <= total && readU32(&bytes[binHeader + 4]) == kBinChunk;
    if (m_hasBin) {
        m_binLength = readU32(&bytes[binHeader]);
        if (m_binLength > total - binHeader - 8) {
            *error = "GLB BIN chunk is longer than the file";
            return false;
        }
        m_bin = &bytes[binHeader + 8];
    }
    return true;
}

std::vector<unsigned char> GlbContainer::withJson(const std::string& json) const
{
    // Chunks are 4-byte aligned: JSON is padded with spaces, BIN with zeros (glTF 2.0, 4.4.3).
    const std::size_t jsonPadded = (json.size() + 3) & ~std::size_t(3);
    const std::size_t binPadded = (m_binLength + 3) & ~std::size_t(3);
    // The header's length is this sum, not the vector's capacity (reserve() may round it up).
    const std::size_t total = 12 + 8 + jsonPadded + (m_hasBin ? 8 + binPadded : 0);
    std::vector<unsigned char> out;
    out.reserve(total);
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    appendU32(&out, 2);
    appendU32(&out, std::uint32_t(total));
    appendU32(&out, std::uint32_t(jsonPadded));
    appendU32(&out, kJsonChunk);
    out.insert(out.end(), json.begin(), json.end());
    out.resize(20 + jsonPadded, ' ');
    if (m_hasBin) {
        appendU32(&out, std::uint32_t(binPadded));
        appendU32(&out, kBinChunk);
        out.insert(out.end(), m_bin, m_bin + m_binLength);
        out.resize(out.size() + (binPadded - m_binLength), 0);
    }
    return out;
}

} // namespace lucent
