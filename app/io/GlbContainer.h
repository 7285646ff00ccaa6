#pragma once
// The binary glTF container (GLB): a 12-byte header, a JSON chunk, an optional BIN chunk. Used to
// edit the JSON of a .glb before tinygltf parses it (EXT_meshopt_compression fallback buffers).
#include <string>
#include <vector>

namespace lucent {

class GlbContainer
{
public:
    /// Splits `bytes`; false with *error when the header or the chunk lengths are inconsistent.
    bool parse(const std::vector<unsigned char>& bytes, std::string* error);
    const std::string& json() const { return m_json; }
    /// The container again, with `json` as its JSON chunk and the BIN chunk unchanged.
    std::vector<unsigned char> withJson(const std::string& json) const;

private:
    std::string m_json;
    const unsigned char* m_bin = nullptr; ///< points into the parsed bytes, which must outlive this
    std::size_t m_binLength = 0;
    bool m_hasBin = false;
};

} // namespace lucent
