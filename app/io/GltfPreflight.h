#pragma once
// Checks a glTF file's bytes for what tinygltf itself cannot survive, before it parses them:
// JSON nested so deep that its recursive JSON code runs out of stack, and Draco-compressed
// primitives whose references its Draco glue follows unchecked (buffer view, buffer, byte
// range, accessors, component types, attribute ids). Everything else tinygltf and the importer
// check themselves.

#include <filesystem>
#include <string>
#include <vector>

namespace lucent {

class GltfPreflight
{
public:
    /// Deepest JSON nesting accepted; real files stay below 20 levels, extras included.
    static constexpr int kMaxJsonDepth = 256;

    /// Empty when tinygltf may parse `bytes` (a .glb when `binary`); otherwise what is wrong,
    /// naming the JSON element. External Draco buffers are read from `folder` under the same
    /// confinement as the load (SceneFileAccess).
    static std::string check(const std::vector<unsigned char>& bytes, bool binary, const std::filesystem::path& folder);
};

} // namespace lucent
