// JSON for the io tests, kept out of the Qt Test sources (moc cannot read raw string literals).
#include "GltfWriterForTests.h"

#include <algorithm>

GltfBlob triangleBlob()
{
    GltfBlob b;
    b.append(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    return b;
}

std::string triangleGltf(const std::string& bufferUri, int byteLength, const std::string& imageUri,
                         const std::string& extraAccessor)
{
    std::string images = imageUri.empty() ? "" :
        R"(,"images":[{"uri":")" + imageUri + R"("}],"textures":[{"source":0}],
           "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}])";
    return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0})" + std::string(imageUri.empty() ? "" : R"(,"material":0)") + R"(}]}],
      "buffers":[{"byteLength":)" + std::to_string(byteLength) + R"(,"uri":")" + bufferUri + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})" +
           extraAccessor + "]" + images + "}";
}

std::string badIndexGltf(GltfBlob b)
{
    b.append(std::vector<std::uint16_t>{0, 1, 7, 0});
    std::string json = R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
      "buffers":[{"byteLength":44,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
    return json;
}

std::string layoutsGltf()
{
    GltfBlob blob;
    std::vector<float> interleaved = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};
    std::size_t vOff = blob.append(interleaved);
    std::vector<std::uint16_t> uv = {0, 0, 65535, 0, 65535, 65535, 0, 65535};
    std::size_t uvOff = blob.append(uv);
    std::vector<std::uint8_t> i8 = {0, 1, 2, 0, 2, 3};
    std::size_t i8Off = blob.append(i8);
    std::vector<std::uint16_t> i16 = {0, 1, 2, 0, 2, 3};
    std::size_t i16Off = blob.append(i16);
    std::vector<std::uint32_t> i32 = {0, 1, 2, 0, 2, 3};
    std::size_t i32Off = blob.append(i32);
    std::vector<std::uint16_t> strip = {0, 1, 3, 2};
    std::size_t stripOff = blob.append(strip);
    std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"name":"parent","matrix":[2,0,0,0, 0,2,0,0, 0,0,2,0, 1,2,3,1],"mesh":0,"children":[1]},
               {"name":"child","translation":[0,1,0],"mesh":1}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3},
                               {"attributes":{"POSITION":0},"indices":4},
                               {"attributes":{"POSITION":0},"indices":5}]},
                {"primitives":[{"attributes":{"POSITION":0},"indices":6,"mode":5},
                               {"attributes":{"POSITION":0},"indices":6,"mode":6},
                               {"attributes":{"POSITION":0}}]}],
      "buffers":[{"byteLength":)" + std::to_string(blob.bin.size()) + R"(,"uri":")" + blob.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteOffset":)" + std::to_string(vOff) + R"(,"byteLength":96,"byteStride":24},
                     {"buffer":0,"byteOffset":)" + std::to_string(uvOff) + R"(,"byteLength":16},
                     {"buffer":0,"byteOffset":)" + std::to_string(i8Off) + R"(,"byteLength":6},
                     {"buffer":0,"byteOffset":)" + std::to_string(i16Off) + R"(,"byteLength":12},
                     {"buffer":0,"byteOffset":)" + std::to_string(i32Off) + R"(,"byteLength":24},
                     {"buffer":0,"byteOffset":)" + std::to_string(stripOff) + R"(,"byteLength":8}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":0,"byteOffset":12,"componentType":5126,"count":4,"type":"VEC3"},
                   {"bufferView":1,"componentType":5123,"normalized":true,"count":4,"type":"VEC2"},
                   {"bufferView":2,"componentType":5121,"count":6,"type":"SCALAR"},
                   {"bufferView":3,"componentType":5123,"count":6,"type":"SCALAR"},
                   {"bufferView":4,"componentType":5125,"count":6,"type":"SCALAR"},
                   {"bufferView":5,"componentType":5123,"count":4,"type":"SCALAR"}]})";
    return json;
}

std::string sparseGltf()
{
    GltfBlob b;
    std::size_t base = b.append(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    std::size_t idx = b.append(std::vector<std::uint16_t>{2, 0});
    std::size_t val = b.append(std::vector<float>{5, 5, 5});
    std::size_t idx2 = b.append(std::vector<std::uint8_t>{1, 0, 0, 0});
    std::size_t val2 = b.append(std::vector<float>{1, 2, 3});
    auto n = [](std::size_t v) { return std::to_string(v); };
    return R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}},{"attributes":{"POSITION":1}}]}],
      "buffers":[{"byteLength":)" + n(b.bin.size()) + R"(,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteOffset":)" + n(base) + R"(,"byteLength":36},
                     {"buffer":0,"byteOffset":)" + n(idx) + R"(,"byteLength":2},
                     {"buffer":0,"byteOffset":)" + n(val) + R"(,"byteLength":12},
                     {"buffer":0,"byteOffset":)" + n(idx2) + R"(,"byteLength":1},
                     {"buffer":0,"byteOffset":)" + n(val2) + R"(,"byteLength":12}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[5,5,5],
                    "sparse":{"count":1,"indices":{"bufferView":1,"componentType":5123},"values":{"bufferView":2}}},
                   {"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,2,3],
                    "sparse":{"count":1,"indices":{"bufferView":3,"componentType":5121},"values":{"bufferView":4}}}]})";
}

std::string extensionsGltf(const std::string& used, const std::string& required)
{
    GltfBlob b = triangleBlob();
    return R"({"asset":{"version":"2.0"},"extensionsUsed":[)" + used + R"(],"extensionsRequired":[)" + required +
           R"(],"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "buffers":[{"byteLength":36,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
}

std::string texturedAttributesGltf(const std::string& pngDataUri)
{
    GltfBlob b;
    std::size_t pos = b.append(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    std::size_t uv1 = b.append(std::vector<float>{0, 0, 1, 0, 0, 1});
    std::size_t col = b.append(std::vector<std::uint8_t>{255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0}); // RGB u8, padded to 4
    auto n = [](std::size_t v) { return std::to_string(v); };
    return R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_texture_transform"],
      "scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
      "images":[{"uri":")" + pngDataUri + R"("}],"textures":[{"source":0}],
      "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"texCoord":0,
          "extensions":{"KHR_texture_transform":{"offset":[0.5,0.25],"rotation":0.3,"scale":[2,3],"texCoord":1}}}},
        "emissiveTexture":{"index":0,"texCoord":1}}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_1":1,"COLOR_0":2},"material":0}]}],
      "buffers":[{"byteLength":)" + n(b.bin.size()) + R"(,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteOffset":)" + n(pos) + R"(,"byteLength":36},
                     {"buffer":0,"byteOffset":)" + n(uv1) + R"(,"byteLength":24},
                     {"buffer":0,"byteOffset":)" + n(col) + R"(,"byteLength":12,"byteStride":4}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"},
                   {"bufferView":2,"componentType":5121,"normalized":true,"count":3,"type":"VEC3"}]})";
}

std::string firstDifference(const lucent::Scene& a, const lucent::Scene& b)
{
    auto cmp = [](const auto& x, const auto& y, const char* what) -> std::string {
        if (x.size() != y.size())
            return std::string(what) + " count";
        for (std::size_t i = 0; i < x.size(); ++i)
            if (!(x[i] == y[i]))
                return std::string(what) + " " + std::to_string(i);
        return {};
    };
    for (std::string d : {cmp(a.meshes, b.meshes, "mesh"), cmp(a.materials, b.materials, "material"),
                          cmp(a.samplers, b.samplers, "sampler"), cmp(a.textures, b.textures, "texture"),
                          cmp(a.cameras, b.cameras, "camera"), cmp(a.lights, b.lights, "light")})
        if (!d.empty())
            return d;
    for (std::size_t i = 0; i < std::min(a.images.size(), b.images.size()); ++i) {
        lucent::Image x = a.images[i], y = b.images[i];
        x.uri = y.uri = {};
        if (!(x == y))
            return "image " + std::to_string(i);
    }
    // Nodes in depth-first order, ids aside.
    auto da = a.depthFirst(), db = b.depthFirst();
    if (da.size() != db.size())
        return "node count";
    for (std::size_t i = 0; i < da.size(); ++i) {
        const lucent::Node& x = *a.node(da[i]);
        const lucent::Node& y = *b.node(db[i]);
        if (x.name != y.name || !(x.transform == y.transform) || x.mesh != y.mesh || x.camera != y.camera ||
            x.light != y.light)
            return "node \"" + x.name + "\"";
    }
    return "node structure";
}


std::string materialExtensionsGltf()
{
    GltfBlob b = triangleBlob();
    return R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_clearcoat","KHR_materials_unlit",
        "KHR_materials_ior","KHR_materials_specular"],
      "scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"extras":{"tag":"hero", "lod" : [1, 2.5], "ok": true}}],
      "materials":[{"name":"coat","extras":{"author":"someone"},"extensions":{
          "KHR_materials_clearcoat":{"clearcoatFactor":0.8,"clearcoatRoughnessFactor":0.1},
          "KHR_materials_ior":{"ior":1.33},
          "KHR_materials_specular":{"specularFactor":0.5,"specularColorFactor":[1,0.5,0.25]}}},
        {"name":"flat","extensions":{"KHR_materials_unlit":{}}}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0},{"attributes":{"POSITION":0},"material":1}]}],
      "buffers":[{"byteLength":36,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
}

std::string instancedGltf()
{
    GltfBlob b = triangleBlob();
    std::size_t t = b.append(std::vector<float>{0, 0, 0, 2, 0, 0, 4, 0, 0});
    auto n = [](std::size_t v) { return std::to_string(v); };
    return R"({"asset":{"version":"2.0"},"extensionsUsed":["EXT_mesh_gpu_instancing"],
      "scenes":[{"nodes":[0]}],
      "nodes":[{"mesh":0,"translation":[0,1,0],"extensions":{"EXT_mesh_gpu_instancing":{"attributes":{"TRANSLATION":1}}}}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "buffers":[{"byteLength":)" + n(b.bin.size()) + R"(,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":)" + n(t) + R"(,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}]})";
}

std::string webpTextureGltf(const std::string& webpDataUri, const std::string& pngDataUri)
{
    GltfBlob b = triangleBlob();
    const bool fallback = !pngDataUri.empty();
    const std::string images = "{\"uri\":\"" + webpDataUri + "\",\"mimeType\":\"image/webp\"}" +
                               (fallback ? ",{\"uri\":\"" + pngDataUri + "\"}" : std::string());
    return R"({"asset":{"version":"2.0"},"extensionsUsed":["EXT_texture_webp"],)" +
           std::string(fallback ? "" : R"("extensionsRequired":["EXT_texture_webp"],)") +
           R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"images":[)" + images + R"(],
      "textures":[{)" + (fallback ? R"("source":1,)" : "") + R"("extensions":{"EXT_texture_webp":{"source":0}}}],
      "materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
      "buffers":[{"byteLength":36,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
}

std::string multiSceneGltf()
{
    GltfBlob b = triangleBlob();
    // Node 0 is shared by scenes 0 and 1 (allowed: the same root in two scenes); node 1 has a
    // child (2); node 3 is in scene 2 only. Scene 1 is the default.
    return R"({"asset":{"version":"2.0"},"scene":1,
      "scenes":[{"name":"First","nodes":[0]},
                {"name":"Main","nodes":[1,0],"extras":{"note":"shown"}},
                {"name":"Extra","nodes":[3],"extras":{"kind":"alt"}}],
      "nodes":[{"name":"shared","mesh":0},{"name":"parent","children":[2],"translation":[1,0,0]},
               {"name":"child","mesh":0},{"name":"only in Extra","mesh":0,"translation":[0,5,0]}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "buffers":[{"byteLength":36,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
}

std::string specularGlossinessGltf(const std::string& sgDataUri, float glossinessFactor, float specularFactor)
{
    GltfBlob b = triangleBlob();
    const std::size_t uv = b.append(std::vector<float>{0, 0, 1, 0, 0, 1});
    const std::string g = std::to_string(glossinessFactor), sp = std::to_string(specularFactor);
    return R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_pbrSpecularGlossiness"],
      "scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"images":[{"uri":")" + sgDataUri + R"("}],
      "samplers":[{"wrapS":33071}],"textures":[{"source":0,"sampler":0}],
      "materials":[{"pbrMetallicRoughness":{"metallicFactor":0.7},
        "extensions":{"KHR_materials_pbrSpecularGlossiness":{"diffuseFactor":[0.5,0.6,0.7,1],
          "diffuseTexture":{"index":0},"specularFactor":[)" + sp + "," + sp + "," + sp + R"(],
          "glossinessFactor":)" + g + R"(,"specularGlossinessTexture":{"index":0,"texCoord":0}}}}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],
      "buffers":[{"byteLength":)" + std::to_string(b.bin.size()) + R"(,"uri":")" + b.dataUri() + R"("}],
      "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":)" + std::to_string(uv) + R"(,"byteLength":24}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}]})";
}
