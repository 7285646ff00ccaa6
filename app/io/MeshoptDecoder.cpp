#include "MeshoptDecoder.h"

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <limits>

namespace lucent {

namespace {
constexpr const char* kExtension = "EXT_meshopt_compression";
// A one-byte buffer tinygltf accepts; decode() replaces it with the real, decoded data.
constexpr const char* kPlaceholderUri = "data:application/octet-stream;base64,AA==";

/// A non-negative integer member; -1 when it is present but not one (negative, fractional, huge).
long long countMember(const tinygltf::Value& ext, const char* name, long long fallback)
{
    if (!ext.IsObject() || !ext.Has(name))
        return fallback;
    const tinygltf::Value& v = ext.Get(name);
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
    return d >= 0.0 && d <= 9.0e15 && d == std::floor(d) ? static_cast<long long>(d) : -1;
}

std::string stringMember(const tinygltf::Value& ext, const char* name, const char* fallback)
{
    if (!ext.IsObject() || !ext.Has(name))
        return fallback;
    const tinygltf::Value& v = ext.Get(name);
    return v.IsString() ? v.Get<std::string>() : fallback;
}

bool fail(std::string* error, std::size_t view, const std::string& what)
{
    *error = "bufferViews[" + std::to_string(view) + "]: " + kExtension + " " + what;
    return false;
}
} // namespace

bool MeshoptDecoder::prepareJson(std::string* json, std::size_t fileSize, std::string* error)
{
    m_fallbackLengths.clear();
    if (json->find(kExtension) == std::string::npos)
        return true;
    nlohmann::json doc = nlohmann::json::parse(*json, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded() || !doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array())
        return true; // tinygltf reports malformed JSON with its own message
    nlohmann::json& buffers = doc["buffers"];
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        nlohmann::json& b = buffers[i];
        if (!b.is_object() || b.contains("uri"))
            continue;
        const auto ext = b.find("extensions");
        if (ext == b.end() || !ext->is_object() || !ext->contains(kExtension))
            continue;
        const nlohmann::json& meshopt = (*ext)[kExtension];
        if (!meshopt.is_object() || meshopt.value("fallback", false) != true)
            continue;
        const auto length = b.find("byteLength");
        if (length == b.end() || !length->is_number_unsigned() || length->get<std::uint64_t>() == 0) {
            *error = "buffers[" + std::to_string(i) + "]: a fallback buffer needs a positive byteLength";
            return false;
        }
        const std::uint64_t bytes = length->get<std::uint64_t>();
        if (bytes / kMaxExpansion > fileSize || bytes > std::numeric_limits<std::uint32_t>::max()) {
            *error = "buffers[" + std::to_string(i) + "]: byteLength " + std::to_string(bytes) +
                     " is more than meshopt compression can expand this file to";
            return false;
        }
        m_fallbackLengths[int(i)] = std::size_t(bytes);
        b["uri"] = kPlaceholderUri;
        b["byteLength"] = 1;
    }
    if (!m_fallbackLengths.empty())
        *json = doc.dump();
    return true;
}

bool MeshoptDecoder::decode(tinygltf::Model* model, std::string* error) const
{
    for (const auto& [index, length] : m_fallbackLengths) {
        if (index >= int(model->buffers.size()))
            continue;
        model->buffers[index].uri.clear();
        model->buffers[index].data.assign(length, 0);
    }
    for (std::size_t v = 0; v < model->bufferViews.size(); ++v) {
        tinygltf::BufferView& view = model->bufferViews[v];
        const auto it = view.extensions.find(kExtension);
        if (it == view.extensions.end())
            continue;
        const tinygltf::Value& ext = it->second;
        const long long source = countMember(ext, "buffer", -1);
        const long long offset = countMember(ext, "byteOffset", 0);
        const long long compressedLength = countMember(ext, "byteLength", -1);
        const long long stride = countMember(ext, "byteStride", -1);
        const long long count = countMember(ext, "count", -1);
        const std::string mode = stringMember(ext, "mode", "");
        const std::string filter = stringMember(ext, "filter", "NONE");

        if (source < 0 || source >= static_cast<long long>(model->buffers.size()))
            return fail(error, v, "names buffer " + std::to_string(source) + ", which does not exist");
        const std::vector<unsigned char>& src = model->buffers[source].data;
        if (offset < 0 || compressedLength < 0 || std::size_t(offset) > src.size() ||
            std::size_t(compressedLength) > src.size() - std::size_t(offset))
            return fail(error, v, "byteOffset + byteLength exceed buffers[" + std::to_string(source) + "]");
        if (count < 0 || stride <= 0 || stride > 256)
            return fail(error, v, "has a bad count or byteStride");
        if (view.buffer < 0 || view.buffer >= int(model->buffers.size()))
            return fail(error, v, "decodes into a buffer that does not exist");
        std::vector<unsigned char>& dst = model->buffers[view.buffer].data;
        const std::size_t decodedSize = std::size_t(count) * std::size_t(stride);
        if (decodedSize > view.byteLength || view.byteOffset > dst.size() || view.byteLength > dst.size() - view.byteOffset)
            return fail(error, v, "count * byteStride does not fit the buffer view");

        // The compressed bytes may sit in the buffer being decoded into (a fallback with a uri).
        std::vector<unsigned char> ownCopy;
        const unsigned char* compressed = src.data() + offset;
        if (source == view.buffer) {
            ownCopy.assign(compressed, compressed + compressedLength);
            compressed = ownCopy.data();
        }
        unsigned char* out = dst.data() + view.byteOffset;
        int status = -1;
        // meshoptimizer asserts on these preconditions; check them so a hostile file gets an error.
        if (mode == "ATTRIBUTES") {
            if (stride % 4 != 0)
                return fail(error, v, "ATTRIBUTES need a byteStride that is a multiple of 4");
            status = meshopt_decodeVertexBuffer(out, std::size_t(count), std::size_t(stride), compressed,
                                                std::size_t(compressedLength));
        } else if (mode == "TRIANGLES" || mode == "INDICES") {
            if (stride != 2 && stride != 4)
                return fail(error, v, mode + " need a byteStride of 2 or 4");
            if (mode == "TRIANGLES" && count % 3 != 0)
                return fail(error, v, "TRIANGLES need a count that is a multiple of 3");
            status = mode == "TRIANGLES"
                         ? meshopt_decodeIndexBuffer(out, std::size_t(count), std::size_t(stride), compressed,
                                                     std::size_t(compressedLength))
                         : meshopt_decodeIndexSequence(out, std::size_t(count), std::size_t(stride), compressed,
                                                       std::size_t(compressedLength));
        } else {
            return fail(error, v, "has an unknown mode \"" + mode + "\"");
        }
        if (status != 0)
            return fail(error, v, "data cannot be decoded (meshopt error " + std::to_string(status) + ")");

        if (filter == "NONE")
            continue;
        if (mode != "ATTRIBUTES")
            return fail(error, v, "filter " + filter + " applies to ATTRIBUTES only");
        if (filter == "OCTAHEDRAL") {
            if (stride != 4 && stride != 8)
                return fail(error, v, "OCTAHEDRAL needs a byteStride of 4 or 8");
            meshopt_decodeFilterOct(out, std::size_t(count), std::size_t(stride));
        } else if (filter == "QUATERNION") {
            if (stride != 8)
                return fail(error, v, "QUATERNION needs a byteStride of 8");
            meshopt_decodeFilterQuat(out, std::size_t(count), std::size_t(stride));
        } else if (filter == "EXPONENTIAL") {
            meshopt_decodeFilterExp(out, std::size_t(count), std::size_t(stride));
        } else {
            return fail(error, v, "has an unknown filter \"" + filter + "\"");
        }
    }
    return true;
}

} // namespace lucent
