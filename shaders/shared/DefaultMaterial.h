// glTF's default material (a primitive with none): white, fully rough, metallic 1, no textures,
// identity texture transforms, IOR 1.5. One definition for the path tracers (CPU and GPU) and
// the raster, which appends it to its material table (GpuScene).
#ifndef LUCENT_DEFAULT_MATERIAL_H
#define LUCENT_DEFAULT_MATERIAL_H
#include "GpuTypes.h"

SHARED_BEGIN

FN GpuMaterial gltfDefaultMaterial()
{
    GpuMaterial m;
    m.baseColorFactor = vec4(1.0f);
    m.emissive = vec4(0.0f);
    m.metallic = 1.0f;
    m.roughness = 1.0f;
    m.normalScale = 0.0f;
    m.occlusionStrength = 0.0f;
    m.baseColorTexture = -1;
    m.metallicRoughnessTexture = -1;
    m.normalTexture = -1;
    m.occlusionTexture = -1;
    m.emissiveTexture = -1;
    m.alphaMode = ALPHA_OPAQUE;
    m.alphaCutoff = 0.0f;
    m.doubleSided = 0;
    m.uvSets = 0;
    m.unlit = 0;
    m.specularWeight = 1.0f;
    m.transmission = 0.0f;
    for (int i = 0; i < TEXTURE_SLOT_COUNT; ++i) {
        m.uvTransform[i * 2] = vec4(1.0f, 0.0f, 0.0f, 0.0f);
        m.uvTransform[i * 2 + 1] = vec4(0.0f, 1.0f, 0.0f, 0.0f);
    }
    m.specularIor = vec4(1.0f, 1.0f, 1.0f, 1.5f);
    m.volume = vec4(0.0f);
    return m;
}

SHARED_END
#endif
