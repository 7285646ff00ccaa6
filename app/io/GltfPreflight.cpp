#include "GltfPreflight.h"

#include "SceneFileAccess.h"

#include <draco/compression/decode.h>
#include <nlohmann/json.hpp>

#include <QByteArray>
#include <QUrl>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>

namespace lucent {

namespace {

using nlohmann::json;

std::uint32_t readU32(const std::vector<unsigned char>& b, std::size_t at)
{
    return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
           std::uint32_t(b[at + 3]) << 24;
}

/// The JSON text and, for a .glb, the BIN chunk, as far as the container's lengths allow.
/// A container broken beyond that is left for tinygltf to refuse.
struct Parts
{
    std::string_view json;
    std::string_view bin;
};

Parts split(const std::vector<unsigned char>& bytes, bool binary)
{
    const char* p = reinterpret_cast<const char*>(bytes.data());
    if (!binary)
        return {std::string_view(p, bytes.size()), {}};
    Parts parts;
    if (bytes.size() < 20)
        return parts;
    const std::size_t jsonLength = std::min<std::size_t>(readU32(bytes, 12), bytes.size() - 20);
    parts.json = std::string_view(p + 20, jsonLength);
    const std::size_t binHeader = 20 + jsonLength;
    if (bytes.size() >= binHeader + 8) {
        const std::size_t binLength = std::min<std::size_t>(readU32(bytes, binHeader), bytes.size() - binHeader - 8);
        parts.bin = std::string_view(p + binHeader + 8, binLength);
    }
    return parts;
}

/// Brackets counted outside strings; stops at the first level past the limit.
bool nestsTooDeep(std::string_view text)
{
    int depth = 0;
    bool inString = false, escaped = false;
    for (char c : text) {
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > GltfPreflight::kMaxJsonDepth)
                return true;
        } else if (c == ']' || c == '}') {
            depth = std::max(depth - 1, 0);
        }
    }
    return false;
}

/// object[key], or null when `object` is not an object or lacks the key (never a copy).
const json& member(const json& object, const char* key)
{
    static const json none;
    if (!object.is_object())
        return none;
    auto it = object.find(key);
    return it == object.end() ? none : *it;
}

/// An index into `array` that tinygltf would read as an int, or -1.
int indexInto(const json& value, const json& array)
{
    if (!value.is_number_integer() || !array.is_array())
        return -1;
    const auto i = value.get<std::int64_t>();
    return i >= 0 && i < std::int64_t(array.size()) && i <= INT_MAX ? int(i) : -1;
}

std::uint64_t unsignedOr(const json& object, const char* key, std::uint64_t fallback)
{
    const json& v = member(object, key);
    return v.is_number_unsigned() ? v.get<std::uint64_t>() : fallback;
}

bool oneOf(const json& accessor, std::initializer_list<int> componentTypes)
{
    const std::uint64_t t = unsignedOr(accessor, "componentType", 0);
    return std::find(componentTypes.begin(), componentTypes.end(), int(t)) != componentTypes.end();
}

/// The bytes of buffers[index] as tinygltf will hold them, or empty when they cannot be had
/// here (tinygltf then fails to load the buffer and refuses the file itself).
std::string bufferBytes(const json& buffer, int index, const Parts& parts, const std::filesystem::path& folder)
{
    const json& uri = member(buffer, "uri");
    if (!uri.is_string())
        return index == 0 ? std::string(parts.bin) : std::string();
    const std::string& text = uri.get_ref<const std::string&>();
    if (text.rfind("data:", 0) == 0) {
        const std::size_t comma = text.find(";base64,");
        if (comma == std::string::npos)
            return {};
        const QByteArray decoded = QByteArray::fromBase64(QByteArray::fromRawData(
            text.data() + comma + 8, qsizetype(text.size() - comma - 8)));
        return std::string(decoded.constData(), std::size_t(decoded.size()));
    }
    // tinygltf percent-decodes the URI before it asks the file callbacks.
    const QByteArray decoded = QUrl::fromPercentEncoding(QByteArray::fromStdString(text)).toUtf8();
    const std::filesystem::path path = folder / decoded.toStdString();
    SceneFileAccess access(folder);
    if (!access.allows(path.string()))
        return {};
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// One KHR_draco_mesh_compression primitive; `where` is its JSON path.
std::string checkDraco(const json& doc, const json& primitive, const json& ext, const std::string& where,
                       const Parts& parts, const std::filesystem::path& folder)
{
    const json& views = member(doc, "bufferViews");
    const json& buffers = member(doc, "buffers");
    const json& accessors = member(doc, "accessors");
    const int v = indexInto(member(ext, "bufferView"), views);
    if (v < 0 || !views[v].is_object())
        return where + ".bufferView names a missing buffer view";
    const json& view = views[v];
    const std::string viewName = "bufferViews[" + std::to_string(v) + "]";
    const int b = indexInto(member(view, "buffer"), buffers);
    if (b < 0 || !buffers[b].is_object())
        return viewName + " names a missing buffer";
    const std::uint64_t offset = unsignedOr(view, "byteOffset", 0), length = unsignedOr(view, "byteLength", 0);
    const std::uint64_t bufferLength = unsignedOr(buffers[b], "byteLength", 0);
    if (offset > bufferLength || length > bufferLength - offset)
        return viewName + " reads past the end of its buffer";

    if (const json& indices = member(primitive, "indices"); !indices.is_null()) {
        const int a = indexInto(indices, accessors);
        if (a < 0 || !accessors[a].is_object() || !oneOf(accessors[a], {5121, 5123, 5125}))
            return where + ": the primitive's indices are not an accessor of unsigned integers";
    }
    const json& attributes = member(ext, "attributes");
    const json& primitiveAttributes = member(primitive, "attributes");
    if (!attributes.is_object() || !primitiveAttributes.is_object())
        return {};
    for (const auto& [name, id] : attributes.items()) {
        if (!id.is_number_integer())
            continue; // tinygltf stops decoding at a non-integer id
        auto target = primitiveAttributes.find(name);
        if (target == primitiveAttributes.end())
            continue; // so it does at an attribute the primitive does not have
        const int a = indexInto(*target, accessors);
        if (a < 0 || !accessors[a].is_object() || !oneOf(accessors[a], {5120, 5121, 5122, 5123, 5125, 5126}))
            return where + ".attributes." + name + " has no accessor of a known component type";
    }

    // Attribute ids are only known once the mesh is decoded: tinygltf dereferences whatever
    // the id finds, so an id the mesh lacks must be caught here.
    const std::string data = bufferBytes(buffers[b], b, parts, folder);
    if (data.empty())
        return {};
    if (offset + length > data.size())
        return viewName + " reads past the end of its buffer";
    draco::DecoderBuffer input;
    input.Init(data.data() + offset, std::size_t(length));
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&input);
    if (!decoded.ok()) // tinygltf would skip it silently and leave the primitive without data
        return where + " cannot be decoded: " + decoded.status().error_msg_string();
    const std::unique_ptr<draco::Mesh>& mesh = decoded.value();
    for (const auto& [name, id] : attributes.items()) {
        if (!id.is_number_integer())
            continue;
        const auto wanted = id.get<std::int64_t>();
        if (wanted < 0 || wanted > INT_MAX || !mesh->GetAttributeByUniqueId(std::uint32_t(wanted)))
            return where + ".attributes." + name + " names draco attribute " + std::to_string(wanted) +
                   ", which the compressed mesh does not have";
    }
    return {};
}

} // namespace

std::string GltfPreflight::check(const std::vector<unsigned char>& bytes, bool binary, const std::filesystem::path& folder)
{
    const Parts parts = split(bytes, binary);
    if (nestsTooDeep(parts.json))
        return "the JSON is nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";

    static const std::string_view kDraco = "KHR_draco_mesh_compression";
    if (std::search(parts.json.begin(), parts.json.end(), kDraco.begin(), kDraco.end()) == parts.json.end())
        return {};
    const json doc = json::parse(parts.json.begin(), parts.json.end(), nullptr, false);
    if (doc.is_discarded() || !doc.is_object())
        return {}; // tinygltf reports the syntax error
    const json& meshes = member(doc, "meshes");
    if (!meshes.is_array())
        return {};
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const json& primitives = member(meshes[m], "primitives");
        if (!primitives.is_array())
            continue;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const json& primitive = primitives[p];
            const json& ext = member(member(primitive, "extensions"), "KHR_draco_mesh_compression");
            if (!ext.is_object())
                continue;
            const std::string where = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) +
                                      "].extensions.KHR_draco_mesh_compression";
            if (std::string problem = checkDraco(doc, primitive, ext, where, parts, folder); !problem.empty())
                return problem;
        }
    }
    return {};
}

} // namespace lucent
