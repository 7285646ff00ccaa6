#pragma once
// Reads glTF accessors into floats or indices with every bound checked, so a malformed file
// gives an error instead of reading past a buffer.

#include <cstdint>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace lucent {

class AccessorReader
{
public:
    explicit AccessorReader(const tinygltf::Model& model) : m_model(model) {}

    /// Components as float (normalized integers mapped to [0,1] or [-1,1]); `components` is
    /// the expected count per element (3 for VEC3). Returns false with `error` set on bad data.
    bool readFloats(int accessor, int components, std::vector<float>* out, std::string* error) const;
    bool readIndices(int accessor, std::vector<std::uint32_t>* out, std::string* error) const;
    std::size_t count(int accessor) const;
    /// Components per element (3 for VEC3), 0 for a missing accessor.
    int componentCount(int accessor) const;
    /// Values (floats or indices) one reader hands out in total. A few bytes of JSON can name a
    /// zero-filled accessor of 2^40 elements, or one big accessor from a thousand primitives:
    /// past this budget reads fail instead of exhausting memory.
    static constexpr std::size_t kMaxValues = std::size_t(1) << 28;

private:
    /// Reads a sparse accessor's indices and value pointer, bounds-checked.
    bool locateSparse(int accessor, std::vector<std::uint32_t>* indices, const unsigned char** values,
                      std::string* error) const;
    bool locate(int accessor, int components, const unsigned char** base, std::size_t* stride,
                std::size_t* elementSize, std::string* error) const;
    /// Takes `values` from the budget, or says why not.
    bool spend(int accessor, std::size_t count, int components, std::string* error) const;
    const tinygltf::Model& m_model;
    mutable std::size_t m_spent = 0;
};

} // namespace lucent
