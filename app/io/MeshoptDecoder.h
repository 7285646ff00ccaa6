#pragma once
// EXT_meshopt_compression: buffer views whose data is meshoptimizer-encoded in another buffer.
//
// The compressed file's "fallback" buffer usually has no data at all (no uri); tinygltf cannot load
// such a buffer, so before parsing, prepareJson() gives each one a one-byte placeholder and
// remembers its real length. After parsing, decode() sizes the fallback buffers and decodes
// every compressed view into its place there, so the rest of the importer reads plain views.
#include <cstdint>
#include <map>
#include <string>

namespace tinygltf {
class Model;
}

namespace lucent {

class MeshoptDecoder
{
public:
    /// `fileSize` bounds what the fallback buffers may claim (decoded data is at most
    /// kMaxExpansion times the file). Returns false with *error naming the element.
    bool prepareJson(std::string* json, std::size_t fileSize, std::string* error);
    /// True when prepareJson() changed the JSON (the caller must parse the changed text).
    bool rewroteJson() const { return !m_fallbackLengths.empty(); }
    /// Decodes every compressed buffer view of the parsed model in place.
    bool decode(tinygltf::Model* model, std::string* error) const;

    /// meshopt's byte codec packs a 16-byte group of equal deltas into 2 bits: 64x is its
    /// best case; filters and index codecs stay below that.
    static constexpr std::size_t kMaxExpansion = 64;

private:
    std::map<int, std::size_t> m_fallbackLengths; ///< buffer index -> real byteLength
};

} // namespace lucent
