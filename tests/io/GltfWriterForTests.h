#pragma once
// Builds small glTF files by hand for the io tests: raw JSON plus a binary buffer, so a test
// can produce exactly the layout (strides, component types, broken offsets) it wants to check.
#include "document/Scene.h"
#include "io/GltfImporter.h"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstring>
#include <string>
#include <vector>

struct GltfBlob
{
    std::vector<unsigned char> bin;

    template <class T>
    std::size_t append(const std::vector<T>& v)
    {
        while (bin.size() % 4)
            bin.push_back(0);
        std::size_t offset = bin.size();
        const auto* p = reinterpret_cast<const unsigned char*>(v.data());
        bin.insert(bin.end(), p, p + v.size() * sizeof(T));
        return offset;
    }

    std::string dataUri() const
    {
        QByteArray b(reinterpret_cast<const char*>(bin.data()), int(bin.size()));
        return "data:application/octet-stream;base64," + b.toBase64().toStdString();
    }
};

/// A one-triangle glTF whose buffer is `bufferUri` and whose image (if any) is `imageUri`.
std::string triangleGltf(const std::string& bufferUri, int byteLength, const std::string& imageUri = {},
                         const std::string& extraAccessor = {});
/// The 36 bytes of one triangle's positions.
GltfBlob triangleBlob();
/// A triangle whose index buffer points past the vertices.
std::string badIndexGltf(GltfBlob b);
/// A quad in u8/u16/u32 indices, a strided view, normalized UVs, a strip, a fan, a non-indexed
/// list, a matrix node and a child.
std::string layoutsGltf();

/// Two triangles with sparse positions: one over a base view, one over zeros (no view).
std::string sparseGltf();
/// A triangle with the given extensionsUsed / extensionsRequired lists (JSON string lists).
std::string extensionsGltf(const std::string& used, const std::string& required);
/// A triangle with TEXCOORD_1, RGB u8 COLOR_0 and a base colour texture with KHR_texture_transform.
std::string texturedAttributesGltf(const std::string& pngDataUri);

/// Two materials: clearcoat + ior + specular, and unlit.
std::string materialExtensionsGltf();
/// One triangle drawn three times through EXT_mesh_gpu_instancing (x = 0, 2, 4; node at y = 1).
std::string instancedGltf();
/// A triangle whose base colour texture is a WebP image (EXT_texture_webp), with a PNG fallback
/// as the core source when `pngDataUri` is not empty (else the extension is required).
std::string webpTextureGltf(const std::string& webpDataUri, const std::string& pngDataUri);
/// A triangle with a KHR_materials_pbrSpecularGlossiness material: diffuse and
/// specular-glossiness textures from `sgDataUri` (both the same image), factors as given.
std::string specularGlossinessGltf(const std::string& sgDataUri, float glossinessFactor, float specularFactor);
/// Three glTF scenes, the second the default; a root shared by two of them; scene extras.
std::string multiSceneGltf();
/// Names the first part of two scenes that differs, so a failing round trip says what broke.
std::string firstDifference(const lucent::Scene& a, const lucent::Scene& b);

/// True when one of the import's warnings contains `text`.
inline bool hasWarning(const lucent::ImportResult& r, const char* text)
{
    for (const std::string& w : r.warnings)
        if (w.find(text) != std::string::npos)
            return true;
    return false;
}

inline bool writeText(const QString& path, const std::string& text)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return f.write(text.data(), qint64(text.size())) == qint64(text.size());
}
