#pragma once
// Flat, GPU-ready arrays the renderer draws: no scene graph, no Qt. RenderSceneBuilder (in the
// document library) produces one from the Document; tests may build one by hand.

#include "GpuTypes.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace lucent {

/// Which parts of a RenderScene changed since the last upload (RenderSceneBuilder fills it).
enum RenderChange : unsigned {
    RenderChangeGeometry = 1u << 0,
    RenderChangeInstances = 1u << 1,
    RenderChangeMaterials = 1u << 2,
    RenderChangeTextures = 1u << 3,
    RenderChangeLights = 1u << 4,
    RenderChangeAll = 0xffu,
};

struct RenderVertex
{
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec4 tangent; ///< w = handedness; (0,0,0,0) when the mesh has none
    glm::vec2 uv1;     ///< TEXCOORD_1
    glm::vec4 color;   ///< COLOR_0, linear; white when the mesh has none
};
static_assert(sizeof(RenderVertex) == 72);

/// A contiguous range of indices drawn with one material.
struct RenderPrimitive
{
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    std::int32_t baseVertex = 0;
    std::int32_t material = -1;
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f}; ///< object space
};

struct RenderMesh
{
    std::uint32_t firstPrimitive = 0;
    std::uint32_t primitiveCount = 0;
};

struct RenderInstance
{
    glm::mat4 world{1.0f};
    std::uint32_t mesh = 0;
    std::uint64_t node = 0; ///< the document node, for picking and selection highlight
};

struct RenderTexture
{
    int width = 0, height = 0;
    std::shared_ptr<const std::vector<std::uint8_t>> rgba; ///< RGBA8, shared with the document
    const std::uint8_t* data = nullptr;                     ///< points into rgba
    bool srgb = false;                                      ///< base colour and emissive are sRGB
    int wrapS = 0x2901, wrapT = 0x2901;                     ///< GL_REPEAT
    int minFilter = 0x2703, magFilter = 0x2601;             ///< trilinear / linear
};

struct RenderCamera
{
    glm::mat4 view{1.0f};
    float yfov = 0.8f;
    float znear = 0.05f;
    float zfar = 0.0f; ///< 0: infinite far plane
    bool orthographic = false;
    float ymag = 1.0f;
    glm::vec3 position() const;
    glm::mat4 projection(float aspect) const;
    bool operator==(const RenderCamera&) const = default;
};

struct RenderScene
{
    std::vector<RenderVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<RenderPrimitive> primitives;
    std::vector<RenderMesh> meshes;
    /// Meshes made for one node (skinned or morphed on the CPU), by node: instances of those
    /// nodes draw them instead of the shared mesh.
    std::unordered_map<std::uint64_t, std::uint32_t> nodeMeshes;
    std::vector<RenderInstance> instances;
    std::vector<shared::GpuMaterial> materials;
    std::vector<RenderTexture> textures;
    std::vector<shared::GpuLight> lights;
    /// Sky and ground radiance of a hemisphere environment: the background, and the ambient
    /// light until VXGI (#6) replaces it. Zero both for a scene lit only by its own lights.
    glm::vec3 skyAmbient{0.10f, 0.12f, 0.16f};
    glm::vec3 groundAmbient{0.035f, 0.03f, 0.025f};
    /// True when the scene has no lights of its own and lights[0] is the builder's default sun.
    bool defaultLight = false;

    /// World-space bounds of all instances; min > max when empty.
    void worldBounds(glm::vec3& lo, glm::vec3& hi) const;
    /// Grows lo/hi by one instance's world-space box (its primitives' boxes, transformed).
    void extendByInstance(const RenderInstance& instance, glm::vec3& lo, glm::vec3& hi) const;
    /// Sphere around worldBounds; a unit sphere at the origin for an empty scene.
    void boundingSphere(glm::vec3& center, float& radius) const;
    std::size_t triangleCount() const;
    /// Whether an instance draws a primitive whose material emits light.
    bool emitsLight() const;
    /// Whether the lights to render by are lights[] as they are: false when lights[0] is the
    /// builder's stand-in sun and the scene emits light itself, which every method (raster,
    /// VXGI, path tracing) then renders without the sun, so that they agree.
    bool useStandInSun() const { return defaultLight && !emitsLight(); }
};

} // namespace lucent
