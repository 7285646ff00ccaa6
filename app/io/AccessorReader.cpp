#include "AccessorReader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>

namespace lucent {

namespace {
int componentBytes(int type)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

float toFloat(const unsigned char* p, int type, bool normalized)
{
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        auto v = static_cast<std::int8_t>(*p);
        return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t v; std::memcpy(&v, p, 2);
        return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        std::int16_t v; std::memcpy(&v, p, 2);
        return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t v; std::memcpy(&v, p, 4); return float(v); }
    case TINYGLTF_COMPONENT_TYPE_INT: { std::int32_t v; std::memcpy(&v, p, 4); return float(v); }
    }
    return 0.0f;
}

/// True when [offset, offset + length) lies inside [0, size); offsets come from the file, so
/// the sum is never formed (it could wrap around).
bool fits(std::size_t offset, std::size_t length, std::size_t size)
{
    return offset <= size && length <= size - offset;
}

std::string accessorName(int index)
{
    return "accessors[" + std::to_string(index) + "]";
}
} // namespace

std::size_t AccessorReader::count(int accessor) const
{
    if (accessor < 0 || accessor >= int(m_model.accessors.size()))
        return 0;
    return m_model.accessors[accessor].count;
}

int AccessorReader::componentCount(int accessor) const
{
    if (accessor < 0 || accessor >= int(m_model.accessors.size()))
        return 0;
    return std::max(tinygltf::GetNumComponentsInType(std::uint32_t(m_model.accessors[accessor].type)), 0);
}

bool AccessorReader::locate(int index, int components, const unsigned char** base, std::size_t* stride,
                            std::size_t* elementSize, std::string* error) const
{
    if (index < 0 || index >= int(m_model.accessors.size())) {
        *error = accessorName(index) + " does not exist";
        return false;
    }
    const tinygltf::Accessor& a = m_model.accessors[index];
    int cb = componentBytes(a.componentType);
    int nc = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
    if (cb == 0 || nc <= 0 || (components > 0 && nc != components)) {
        *error = accessorName(index) + " has an unexpected type";
        return false;
    }
    *elementSize = std::size_t(cb) * nc;
    if (a.bufferView < 0) {
        *base = nullptr; // all zeros (sparse-only accessors are completed in #3)
        *stride = *elementSize;
        return true;
    }
    if (a.bufferView >= int(m_model.bufferViews.size())) {
        *error = accessorName(index) + " names a missing buffer view";
        return false;
    }
    const tinygltf::BufferView& v = m_model.bufferViews[a.bufferView];
    const std::string viewName = "bufferViews[" + std::to_string(a.bufferView) + "]";
    if (v.buffer < 0 || v.buffer >= int(m_model.buffers.size())) {
        *error = viewName + " names a missing buffer";
        return false;
    }
    const tinygltf::Buffer& b = m_model.buffers[v.buffer];
    *stride = v.byteStride ? v.byteStride : *elementSize;
    if (!fits(v.byteOffset, v.byteLength, b.data.size())) {
        *error = viewName + " reads past the end of its buffer";
        return false;
    }
    // Every element must lie inside the view: the last one starts (count - 1) strides in.
    const bool inside = a.count == 0 || (fits(a.byteOffset, *elementSize, v.byteLength) &&
                                         (a.count - 1) <= (v.byteLength - a.byteOffset - *elementSize) / *stride);
    if (!inside) {
        *error = accessorName(index) + " reads past the end of its buffer";
        return false;
    }
    *base = b.data.data() + v.byteOffset + a.byteOffset;
    return true;
}

bool AccessorReader::locateSparse(int index, std::vector<std::uint32_t>* indices, const unsigned char** values,
                                  std::string* error) const
{
    const tinygltf::Accessor& a = m_model.accessors[index];
    const auto& sp = a.sparse;
    const std::string name = accessorName(index) + ": sparse accessor";
    auto view = [&](int v, std::size_t offset, std::size_t bytes, const unsigned char** out) {
        if (v < 0 || v >= int(m_model.bufferViews.size())) {
            *error = name + " names a missing buffer view";
            return false;
        }
        const tinygltf::BufferView& bv = m_model.bufferViews[v];
        if (bv.buffer < 0 || bv.buffer >= int(m_model.buffers.size()) ||
            !fits(bv.byteOffset, bv.byteLength, m_model.buffers[bv.buffer].data.size()) || !fits(offset, bytes, bv.byteLength)) {
            *error = name + " reads past the end of its buffer";
            return false;
        }
        *out = m_model.buffers[bv.buffer].data.data() + bv.byteOffset + offset;
        return true;
    };
    if (sp.count < 0 || std::size_t(sp.count) > a.count) {
        *error = name + " has more entries than elements";
        return false;
    }
    const std::size_t n = std::size_t(sp.count);
    const int ib = componentBytes(sp.indices.componentType);
    if (ib == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        *error = name + " has indices that are not unsigned integers";
        return false;
    }
    const unsigned char* ip = nullptr;
    if (!view(sp.indices.bufferView, std::size_t(sp.indices.byteOffset), n * std::size_t(ib), &ip))
        return false;
    const std::size_t elementSize = std::size_t(componentBytes(a.componentType)) *
                                    std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(a.type)));
    if (!view(sp.values.bufferView, std::size_t(sp.values.byteOffset), n * elementSize, values))
        return false;
    indices->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t v = 0;
        if (ib == 1)
            v = ip[i];
        else if (ib == 2) {
            std::uint16_t s; std::memcpy(&s, ip + i * 2, 2); v = s;
        } else
            std::memcpy(&v, ip + i * 4, 4);
        if (v >= a.count) {
            *error = name + " replaces element " + std::to_string(v) + " of " + std::to_string(a.count);
            return false;
        }
        (*indices)[i] = v;
    }
    return true;
}

bool AccessorReader::spend(int index, std::size_t count, int components, std::string* error) const
{
    const std::size_t left = kMaxValues - m_spent;
    if (components <= 0 || count > left / std::size_t(components)) {
        *error = accessorName(index) + " has " + std::to_string(count) +
                 " elements: the file asks for more vertex data than Lucent accepts";
        return false;
    }
    m_spent += count * std::size_t(components);
    return true;
}

bool AccessorReader::readFloats(int index, int components, std::vector<float>* out, std::string* error) const
{
    const unsigned char* base = nullptr;
    std::size_t stride = 0, elementSize = 0;
    if (!locate(index, components, &base, &stride, &elementSize, error))
        return false;
    const tinygltf::Accessor& a = m_model.accessors[index];
    if (!spend(index, a.count, components, error))
        return false;
    int cb = componentBytes(a.componentType);
    out->assign(a.count * std::size_t(components), 0.0f);
    if (base)
        for (std::size_t i = 0; i < a.count; ++i)
            for (int c = 0; c < components; ++c)
                (*out)[i * components + c] = toFloat(base + i * stride + std::size_t(c) * cb, a.componentType, a.normalized);
    if (a.sparse.isSparse) {
        std::vector<std::uint32_t> targets;
        const unsigned char* values = nullptr;
        if (!locateSparse(index, &targets, &values, error))
            return false;
        for (std::size_t i = 0; i < targets.size(); ++i)
            for (int c = 0; c < components; ++c)
                (*out)[targets[i] * components + c] =
                    toFloat(values + i * elementSize + std::size_t(c) * cb, a.componentType, a.normalized);
    }
    return true;
}

bool AccessorReader::readIndices(int index, std::vector<std::uint32_t>* out, std::string* error) const
{
    const unsigned char* base = nullptr;
    std::size_t stride = 0, elementSize = 0;
    if (!locate(index, 1, &base, &stride, &elementSize, error))
        return false;
    const tinygltf::Accessor& a = m_model.accessors[index];
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        *error = accessorName(index) + " holds indices that are not unsigned";
        return false;
    }
    if (!spend(index, a.count, 1, error))
        return false;
    auto read = [&](const unsigned char* p) {
        std::uint32_t v = 0;
        if (elementSize == 1)
            v = *p;
        else if (elementSize == 2) {
            std::uint16_t s; std::memcpy(&s, p, 2); v = s;
        } else
            std::memcpy(&v, p, 4);
        return v;
    };
    out->assign(a.count, 0u);
    if (base)
        for (std::size_t i = 0; i < a.count; ++i)
            (*out)[i] = read(base + i * stride);
    if (a.sparse.isSparse) {
        std::vector<std::uint32_t> targets;
        const unsigned char* values = nullptr;
        if (!locateSparse(index, &targets, &values, error))
            return false;
        for (std::size_t i = 0; i < targets.size(); ++i)
            (*out)[targets[i]] = read(values + i * elementSize);
    }
    return true;
}

} // namespace lucent
