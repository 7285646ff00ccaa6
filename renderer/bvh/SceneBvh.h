#pragma once
// Ray queries over a whole RenderScene: one BLAS per mesh in object space (instances of one mesh,
// EXT_mesh_gpu_instancing included, share it) and a TLAS over the instances' world boxes in the
// same GpuBvhNode layout, its leaves naming instances. Rays enter an instance through its inverse
// matrix without renormalising the direction, so t is the same world-space parameter in every
// BLAS and one running nearest hit serves them all.
//
// update() follows RenderChange bits: moved instances rebuild only the TLAS (cheap: one box per
// instance); a geometry change compares each mesh's triangles with the BLAS it had, keeps the
// unchanged ones, refits the skinned and morphed per-node copies (RenderScene::nodeMeshes, built
// without pre-splitting for this) and rebuilds the rest.
//
// An instance whose matrix is singular (a zero scale) has no instance space to trace in and is
// left out; one flattened along a single axis still rasterises as a flat shape, which rays miss.

#include "Bvh.h"
#include "BvhBuilder.h"
#include "BvhTraversal.h"
#include "WideBvh.h"
#include "scene/RenderScene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace lucent {

/// One mesh's bottom-level tree and what its triangles came from.
struct SceneBlas
{
    Bvh bvh;     ///< the binary tree: what the GPU traverses and the refit updates
    WideBvh wide; ///< the same tree collapsed for the CPU's SIMD traversal (what queries here use)
    std::vector<BvhTriangle> triangles;       ///< object space, the primitives' triangles in order
    std::vector<glm::uvec3> triangleVertices; ///< per triangle: indices into RenderScene::vertices
    std::vector<std::uint32_t> primitiveOf;   ///< per triangle: index into RenderScene::primitives
    std::vector<std::uint32_t> firstTriangle; ///< per primitive of the mesh: its first triangle here
    std::vector<std::int32_t> materials;      ///< per primitive of the mesh
    std::uint32_t firstPrimitive = 0;
    bool built = false;                       ///< false for meshes no instance uses (not built)
    bool refittable = false;                  ///< a nodeMeshes copy: built without pre-splitting
    double buildMilliseconds = 0;             ///< its last full build (binary tree and wide layout)
    std::uint64_t node = 0;                   ///< for a refittable copy: the node it deforms
};

struct SceneBvhHit
{
    float t = INFINITY;
    float u = 0, v = 0; ///< barycentric weights of the triangle's second and third vertex
    std::uint32_t instance = ~0u;      ///< index into RenderScene::instances
    std::uint32_t mesh = ~0u;          ///< index into RenderScene::meshes
    std::uint32_t primitive = ~0u;     ///< index into RenderScene::primitives
    std::uint32_t triangle = ~0u;      ///< within the primitive: indices firstIndex + 3 * triangle
    std::uint32_t meshTriangle = ~0u;  ///< index into the mesh's SceneBlas::triangles
    std::int32_t material = -1;        ///< the primitive's material
    /// World space, interpolated from the triangle's world-space corners by (u, v): off the
    /// triangle's plane by a few ulps of positionScale at most, whatever the ray's length (origin
    /// + t * direction would be off by ulps of the distance travelled).
    glm::vec3 position{0.0f};
    float positionScale = 0.0f;        ///< largest |coordinate| of the triangle's world corners
    glm::vec3 normal{0.0f};            ///< geometric, world space, unit; the front side of the
                                       ///< object-space winding (inverse transpose: glTF mirroring)
    bool hit() const { return instance != ~0u; }
};

struct SceneBvhOptions
{
    BvhQuality quality = BvhQuality::High; ///< for the BLASes (refittable ones skip pre-splitting)
    int threads = 0;                       ///< 0: all hardware threads
    /// For the CPU's queries, merge the meshes that one instance each uses (and that are not
    /// refitted) into world-space trees, one for the opaque meshes and one for the see-through
    /// ones (seeThroughMeshes()): a ray then walks one tree where it walked the TLAS and every
    /// overlapping BLAS in turn. The BLASes and the TLAS stay as they are (the GPU's layout, the
    /// statistics, the traversal heat). Costs a second build over the merged triangles, so only
    /// the CPU path tracer asks for it.
    bool mergeForCpu = false;
};

/// What a build or update did, with times in milliseconds.
struct SceneBvhReport
{
    std::size_t blasBuilt = 0, blasRefitted = 0, blasKept = 0;
    bool tlasBuilt = false;
    std::size_t tlasInstances = 0; ///< instances in the TLAS (those with geometry and an invertible matrix)
    double blasMilliseconds = 0, refitMilliseconds = 0, tlasMilliseconds = 0;
    std::size_t mergedBuilt = 0;   ///< world-space trees built for the CPU (mergeForCpu)
};

class SceneBvh
{
public:
    explicit SceneBvh(SceneBvhOptions options = {});

    SceneBvhReport build(const RenderScene& scene);
    /// Brings the trees up to date with `scene` after the changes named by `changes`
    /// (RenderChange bits); bits other than geometry and instances change nothing here.
    SceneBvhReport update(const RenderScene& scene, unsigned changes);

    /// The nearest hit in (ray.tMin, min(ray.tMax, hit.t)); `hit` is updated only when found.
    bool intersectClosest(const BvhRay& ray, SceneBvhHit& hit) const;
    /// intersectClosest that also adds the nodes it entered and the triangles it tested to
    /// `stats` (the traversal heat AOV). It walks the BLASes' binary trees, the layout the GPU
    /// traverses, so both backends count the same figure for the same ray; the hit is the same
    /// as intersectClosest's up to ties between equally near triangles. The uncounted query
    /// above has no counters in it.
    bool intersectClosest(const BvhRay& ray, SceneBvhHit& hit, BvhTraversalStats& stats) const;
    /// Whether anything lies in (ray.tMin, ray.tMax): shadow rays.
    bool intersectAny(const BvhRay& ray) const;

    /// A selection of meshes by index (1 = in it), for queries that look at part of the scene:
    /// a shadow ray first asks, by any-hit, whether opaque geometry blocks it, and walks the hits
    /// one by one only through the meshes with see-through materials.
    using MeshMask = std::vector<std::uint8_t>;
    /// intersectAny over the instances whose mesh is (in == true) or is not in `mask`.
    bool intersectAny(const BvhRay& ray, const MeshMask& mask, bool in) const;
    /// intersectClosest over the instances whose mesh is (in == true) or is not in `mask`.
    bool intersectClosest(const BvhRay& ray, SceneBvhHit& hit, const MeshMask& mask, bool in) const;

    /// Per mesh, 1 where a primitive's material is not opaque (alpha mask or blend): what the
    /// path tracer's shadow rays walk hit by hit.
    const MeshMask& seeThroughMeshes() const { return seeThrough_; }
    /// With mergeForCpu: how many world-space trees the CPU queries walk, and the instances in them.
    std::size_t mergedTreeCount() const { return groups_.size(); }
    std::size_t mergedInstanceCount() const;

    const Bvh& tlas() const { return tlas_; }
    /// By mesh index; entries of meshes no instance uses are not built.
    const std::vector<SceneBlas>& blases() const { return blases_; }
    std::size_t builtBlasCount() const;
    /// TLAS leaves hold indices into this list: the instance each entry stands for.
    std::span<const std::uint32_t> tlasInstances() const { return entryInstance_; }
    /// Bytes allocated for the trees and what they keep per triangle (vector capacities): the
    /// BLASes' binary and wide nodes, references, triangles and their maps, the TLAS and entries.
    std::size_t bytes() const;

private:
    struct Entry
    {
        glm::mat4 toObject;  ///< inverse of the world matrix (computed in double)
        glm::mat3 toNormal;  ///< transpose of toObject's linear part
        std::uint32_t instance, mesh;
        glm::mat4 world;     ///< the instance's world matrix (hit positions from the corners)
        glm::vec3 boxMin, boxMax; ///< its TLAS box: the world box of the BLAS's root, padded
    };

    /// Instances merged in world space (SceneBvhOptions::mergeForCpu).
    struct MergedTree
    {
        WideBvh wide;                              ///< over the members' triangles in world space
        std::vector<std::uint32_t> memberOf;       ///< per merged triangle: index into members
        std::vector<std::uint32_t> meshTriangleOf; ///< per merged triangle: its index in the mesh's SceneBlas
        std::vector<std::uint32_t> members;        ///< entries_ indices
        std::vector<std::uint32_t> meshes;         ///< per member: its mesh (what a mask looks at)
        std::vector<glm::mat4> worlds;             ///< per member: the matrix the tree was built with
    };
    static constexpr std::uint32_t kMergedItem = 0x80000000u;

    /// The object-space triangles of one mesh, as a BLAS without its tree.
    SceneBlas extract(const RenderScene& scene, std::uint32_t mesh) const;
    /// seeThrough_ from the scene's materials; true (and every mesh marked changed) when it changed.
    bool updateSeeThrough(const RenderScene& scene);
    /// After buildTlas: the merged trees, and the CPU's top level over them and the other entries.
    void buildCpuTrees(SceneBvhReport& report);
    void buildBlas(SceneBlas& blas, SceneBvhReport& report) const;
    void syncBlases(const RenderScene& scene, bool geometryChanged, SceneBvhReport& report);
    void buildTlas(const RenderScene& scene, SceneBvhReport& report);
    /// The hit's fields from entries_[entry]'s mesh triangle and the traversal's nearest hit.
    void fillHit(std::uint32_t entry, std::uint32_t meshTriangle, const BvhHit& best, SceneBvhHit& hit) const;
    template <bool AnyHit, bool Counting = false>
    bool traverse(const BvhRay& ray, SceneBvhHit& hit, BvhTraversalStats* stats = nullptr, const MeshMask* mask = nullptr,
                  bool in = false) const;

    SceneBvhOptions options_;
    std::vector<SceneBlas> blases_;
    Bvh tlas_;
    std::vector<Entry> entries_;
    std::vector<std::uint32_t> entryInstance_;
    MeshMask seeThrough_;
    std::vector<char> meshChanged_; ///< per mesh: built or refitted by the last syncBlases
    std::vector<MergedTree> groups_;
    /// What the CPU queries walk when groups_ is not empty (else tlas_): its leaves name
    /// cpuItems_, each an entries_ index or kMergedItem | a groups_ index.
    Bvh cpuTlas_;
    std::vector<std::uint32_t> cpuItems_;
};

} // namespace lucent
