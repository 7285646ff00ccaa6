#include "SceneBvh.h"

#include "BvhBuildTree.h"
#include "BvhRefit.h"
#include "BvhSlabTest.h"
#include "MemoryReport.h"
#include "SweepSahBuilder.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cstring>
#include <thread>
#include <unordered_map>

namespace lucent {

namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

bool finite(const glm::dmat4& m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                return false;
    return true;
}

bool sameTriangles(const std::vector<BvhTriangle>& a, const std::vector<BvhTriangle>& b)
{
    // Bitwise: a NaN vertex that stayed NaN is no change.
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(BvhTriangle)) == 0);
}

bool sameMatrices(const std::vector<glm::mat4>& a, const std::vector<glm::mat4>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::mat4)) == 0);
}

/// The top-level build: the sweep builder over instance boxes, one per leaf. A leaf's cost is a
/// ray transform and a BLAS traversal, far more than a box test, so every instance gets a box.
Bvh buildTopLevel(const std::vector<BvhReference>& refs, int threadOption)
{
    BvhBuildOptions o;
    o.quality = BvhQuality::Medium;
    o.allowSplits = false;
    o.maxLeafTriangles = 1;
    const int threads = threadOption > 0 ? threadOption : std::max(1, int(std::thread::hardware_concurrency()));
    BvhBuildTree tree(refs.size());
    std::vector<std::uint32_t> entryAt = SweepSahBuilder(refs, o, threads, tree).build();
    return tree.compact(entryAt);
}

} // namespace

SceneBvh::SceneBvh(SceneBvhOptions options) : options_(options)
{
    tlas_.nodes.resize(2);
    tlas_.nodes[0].min = glm::vec3(FLT_MAX);
    tlas_.nodes[0].max = glm::vec3(-FLT_MAX);
}

SceneBvhReport SceneBvh::build(const RenderScene& scene)
{
    blases_.clear();
    return update(scene, RenderChangeAll);
}

SceneBvhReport SceneBvh::update(const RenderScene& scene, unsigned changes)
{
    SceneBvhReport report;
    const bool geometry = changes & RenderChangeGeometry;
    if (!geometry && !(changes & RenderChangeInstances)) {
        // Materials alone touch no tree, unless one turned see-through or opaque: its mesh
        // then belongs in the other merged tree.
        if ((changes & RenderChangeMaterials) && options_.mergeForCpu) {
            std::fill(meshChanged_.begin(), meshChanged_.end(), 0);
            if (updateSeeThrough(scene))
                buildCpuTrees(report);
        }
        return report;
    }
    syncBlases(scene, geometry, report);
    updateSeeThrough(scene);
    buildTlas(scene, report);
    buildCpuTrees(report);
    return report;
}

bool SceneBvh::updateSeeThrough(const RenderScene& scene)
{
    MeshMask seeThrough(blases_.size(), 0);
    for (std::size_t m = 0; m < blases_.size(); ++m)
        for (std::int32_t material : blases_[m].materials)
            if (material >= 0 && std::size_t(material) < scene.materials.size() &&
                scene.materials[std::size_t(material)].alphaMode != ALPHA_OPAQUE)
                seeThrough[m] = 1;
    if (seeThrough == seeThrough_)
        return false;
    seeThrough_ = std::move(seeThrough);
    meshChanged_.assign(blases_.size(), 1);
    return true;
}

std::size_t SceneBvh::mergedInstanceCount() const
{
    std::size_t n = 0;
    for (const MergedTree& g : groups_)
        n += g.members.size();
    return n;
}

std::size_t SceneBvh::builtBlasCount() const
{
    return std::size_t(std::count_if(blases_.begin(), blases_.end(), [](const SceneBlas& b) { return b.built; }));
}

static std::size_t treeBytes(const Bvh& bvh) { return vectorBytes(bvh.nodes) + vectorBytes(bvh.triangleRefs); }

std::size_t SceneBvh::bytes() const
{
    std::size_t n = vectorBytes(blases_) + treeBytes(tlas_) + vectorBytes(entries_) + vectorBytes(entryInstance_) +
                    vectorBytes(seeThrough_) + vectorBytes(meshChanged_) + vectorBytes(groups_) + treeBytes(cpuTlas_) +
                    vectorBytes(cpuItems_);
    for (const MergedTree& g : groups_)
        n += vectorBytes(g.wide.nodes4) + vectorBytes(g.wide.nodes8) + vectorBytes(g.wide.groups4) +
             vectorBytes(g.wide.groups8) + vectorBytes(g.wide.triangle) + vectorBytes(g.memberOf) +
             vectorBytes(g.meshTriangleOf) + vectorBytes(g.members) + vectorBytes(g.meshes) + vectorBytes(g.worlds);
    for (const SceneBlas& b : blases_)
        n += treeBytes(b.bvh) + vectorBytes(b.wide.nodes4) + vectorBytes(b.wide.nodes8) + vectorBytes(b.wide.groups4) +
             vectorBytes(b.wide.groups8) + vectorBytes(b.wide.triangle) + vectorBytes(b.triangles) +
             vectorBytes(b.triangleVertices) + vectorBytes(b.primitiveOf) + vectorBytes(b.firstTriangle) +
             vectorBytes(b.materials);
    return n;
}

SceneBlas SceneBvh::extract(const RenderScene& scene, std::uint32_t mesh) const
{
    SceneBlas b;
    const RenderMesh& m = scene.meshes[mesh];
    b.firstPrimitive = m.firstPrimitive;
    const std::uint32_t endPrimitive =
        std::min<std::uint32_t>(m.firstPrimitive + m.primitiveCount, std::uint32_t(scene.primitives.size()));
    std::size_t count = 0;
    for (std::uint32_t p = m.firstPrimitive; p < endPrimitive; ++p)
        count += scene.primitives[p].indexCount / 3;
    b.triangles.reserve(count);
    b.triangleVertices.reserve(count);
    b.primitiveOf.reserve(count);
    const glm::vec3 nan(NAN);
    for (std::uint32_t p = m.firstPrimitive; p < endPrimitive; ++p) {
        const RenderPrimitive& prim = scene.primitives[p];
        b.firstTriangle.push_back(std::uint32_t(b.triangles.size()));
        b.materials.push_back(prim.material);
        for (std::uint32_t i = 0; i + 2 < prim.indexCount; i += 3) {
            glm::uvec3 vertex;
            glm::vec3 position[3];
            for (int k = 0; k < 3; ++k) {
                // An index outside the arrays makes a NaN triangle: in no leaf, never hit.
                const std::size_t at = std::size_t(prim.firstIndex) + i + k;
                const std::int64_t v = at < scene.indices.size() ? std::int64_t(prim.baseVertex) + scene.indices[at] : -1;
                const bool valid = v >= 0 && std::size_t(v) < scene.vertices.size();
                vertex[k] = valid ? std::uint32_t(v) : ~0u;
                position[k] = valid ? scene.vertices[std::size_t(v)].position : nan;
            }
            b.triangles.push_back({position[0], position[1], position[2]});
            b.triangleVertices.push_back(vertex);
            b.primitiveOf.push_back(p);
        }
    }
    return b;
}

void SceneBvh::buildBlas(SceneBlas& blas, SceneBvhReport& report) const
{
    BvhBuildOptions o;
    o.quality = options_.quality;
    o.threads = options_.threads;
    o.allowSplits = !blas.refittable;
    const auto start = Clock::now();
    blas.bvh = buildBvh(blas.triangles, o);
    blas.wide = buildWideBvh(blas.bvh, blas.triangles);
    blas.built = true;
    blas.buildMilliseconds = millisecondsSince(start);
    report.blasMilliseconds += blas.buildMilliseconds;
    ++report.blasBuilt;
}

void SceneBvh::syncBlases(const RenderScene& scene, bool geometryChanged, SceneBvhReport& report)
{
    const std::size_t meshCount = scene.meshes.size();
    std::vector<char> used(meshCount, 0);
    for (const RenderInstance& inst : scene.instances)
        if (inst.mesh < meshCount)
            used[inst.mesh] = 1;
    std::unordered_map<std::uint32_t, std::uint64_t> nodeOfCopy;
    for (const auto& [node, mesh] : scene.nodeMeshes)
        nodeOfCopy[mesh] = node;

    meshChanged_.assign(meshCount, 0);
    std::vector<SceneBlas> old;
    if (geometryChanged) {
        old = std::move(blases_);
        blases_.clear();
    }
    blases_.resize(meshCount);
    for (std::uint32_t m = 0; m < meshCount; ++m) {
        if (!used[m] || (!geometryChanged && blases_[m].built))
            continue; // unused meshes are built when an instance first needs them
        const std::size_t kept = report.blasKept;
        SceneBlas fresh = extract(scene, m);
        if (auto it = nodeOfCopy.find(m); it != nodeOfCopy.end()) {
            fresh.refittable = true;
            fresh.node = it->second;
        }
        if (m < old.size() && old[m].built && old[m].refittable == fresh.refittable) {
            SceneBlas& before = old[m];
            if (sameTriangles(before.triangles, fresh.triangles)) {
                fresh.bvh = std::move(before.bvh);
                fresh.wide = std::move(before.wide);
                fresh.built = true;
                ++report.blasKept;
            } else if (fresh.refittable && before.node == fresh.node &&
                       before.triangles.size() == fresh.triangles.size()) {
                // The same node's deformed copy: same triangles in the same order, moved.
                const auto start = Clock::now();
                fresh.bvh = std::move(before.bvh);
                refitBvh(fresh.bvh, fresh.triangles);
                // The wide layout copies the boxes and the triangles: collapsed again (a few
                // milliseconds per 100k triangles, far below a rebuild).
                fresh.wide = buildWideBvh(fresh.bvh, fresh.triangles);
                fresh.built = true;
                report.refitMilliseconds += millisecondsSince(start);
                ++report.blasRefitted;
            }
        }
        if (!fresh.built)
            buildBlas(fresh, report);
        meshChanged_[m] = report.blasKept == kept ? 1 : 0;
        blases_[m] = std::move(fresh);
    }
}

void SceneBvh::buildTlas(const RenderScene& scene, SceneBvhReport& report)
{
    const auto start = Clock::now();
    entries_.clear();
    entryInstance_.clear();
    std::vector<BvhReference> refs;
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
        const RenderInstance& inst = scene.instances[i];
        if (inst.mesh >= blases_.size() || !blases_[inst.mesh].built || bvhIsEmpty(blases_[inst.mesh].bvh))
            continue;
        // A singular or non-finite matrix flattens the instance to nothing a ray can hit.
        const glm::dmat4 world(inst.world);
        const double det = glm::determinant(world);
        if (!finite(world) || !std::isfinite(det) || det == 0.0)
            continue;
        const glm::dmat4 inverse = glm::inverse(world);
        if (!finite(inverse))
            continue;
        const shared::GpuBvhNode& root = blases_[inst.mesh].bvh.nodes[0];
        glm::dvec3 lo(INFINITY), hi(-INFINITY);
        for (int c = 0; c < 8; ++c) {
            glm::dvec3 corner((c & 1) ? root.max.x : root.min.x, (c & 2) ? root.max.y : root.min.y,
                              (c & 4) ? root.max.z : root.min.z);
            glm::dvec3 w = glm::dvec3(world * glm::dvec4(corner, 1.0));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        // Rays reach the BLAS through a float inverse matrix, a few ulps away from the exact
        // preimage of the world ray: the world box is padded by more than that.
        const glm::dvec3 pad = (glm::abs(lo) + glm::abs(hi) + (hi - lo)) * 1e-6;
        const glm::vec3 flo(lo - pad), fhi(hi + pad);
        if (!finite(flo) || !finite(fhi))
            continue;
        const glm::mat4 toObject(inverse);
        entries_.push_back({toObject, glm::transpose(glm::mat3(toObject)), i, inst.mesh, inst.world, flo, fhi});
        entryInstance_.push_back(i);
        refs.push_back({flo, std::uint32_t(refs.size()), fhi});
    }

    if (refs.empty()) {
        tlas_ = Bvh{};
        tlas_.nodes.resize(2);
        tlas_.nodes[0].min = glm::vec3(FLT_MAX);
        tlas_.nodes[0].max = glm::vec3(-FLT_MAX);
    } else {
        tlas_ = buildTopLevel(refs, options_.threads);
    }
    report.tlasBuilt = true;
    report.tlasInstances = entries_.size();
    report.tlasMilliseconds = millisecondsSince(start);
}

void SceneBvh::buildCpuTrees(SceneBvhReport& report)
{
    std::vector<MergedTree> old = std::move(groups_);
    groups_.clear();
    cpuItems_.clear();
    cpuTlas_ = Bvh{};
    std::vector<char> merged(entries_.size(), 0);
    if (options_.mergeForCpu) {
        std::vector<std::uint32_t> uses(blases_.size(), 0);
        for (const Entry& e : entries_)
            ++uses[e.mesh];
        // Opaque and see-through meshes apart: the path tracer's shadow rays ask the opaque
        // ones by any-hit and walk the see-through ones hit by hit.
        std::vector<std::uint32_t> candidates[2];
        for (std::uint32_t i = 0; i < entries_.size(); ++i) {
            const Entry& e = entries_[i];
            if (uses[e.mesh] == 1 && !blases_[e.mesh].refittable)
                candidates[seeThrough_[e.mesh] ? 1 : 0].push_back(i);
        }
        for (const std::vector<std::uint32_t>& members : candidates) {
            if (members.size() < 2)
                continue; // one instance alone gains nothing from world space
            MergedTree g;
            g.members = members;
            bool changed = false;
            for (std::uint32_t i : members) {
                g.meshes.push_back(entries_[i].mesh);
                g.worlds.push_back(entries_[i].world);
                changed |= meshChanged_[entries_[i].mesh] != 0;
                merged[i] = 1;
            }
            // The same meshes with the same triangles under the same matrices: the same tree.
            for (MergedTree& before : old)
                if (!changed && before.meshes == g.meshes && sameMatrices(before.worlds, g.worlds)) {
                    g.wide = std::move(before.wide);
                    g.memberOf = std::move(before.memberOf);
                    g.meshTriangleOf = std::move(before.meshTriangleOf);
                    break;
                }
            if (g.wide.nodeCount() == 0) {
                std::vector<BvhTriangle> world;
                for (std::uint32_t k = 0; k < members.size(); ++k) {
                    const Entry& e = entries_[members[k]];
                    const SceneBlas& blas = blases_[e.mesh];
                    for (std::uint32_t t = 0; t < blas.triangles.size(); ++t) {
                        // The corners exactly as fillHit computes them, so that the hit
                        // position lies on the triangle this tree tested.
                        const BvhTriangle& tri = blas.triangles[t];
                        world.push_back({glm::vec3(e.world * glm::vec4(tri.v0, 1.0f)), glm::vec3(e.world * glm::vec4(tri.v1, 1.0f)),
                                         glm::vec3(e.world * glm::vec4(tri.v2, 1.0f))});
                        g.memberOf.push_back(k);
                        g.meshTriangleOf.push_back(t);
                    }
                }
                // At most Medium: on FlightHelmet (95k triangles in five meshes, 192x192, 128 spp)
                // High took 0.34 s against Medium's 0.11 s for the same tracing time (1.85 s).
                BvhBuildOptions o;
                o.quality = std::min(options_.quality, BvhQuality::Medium);
                o.threads = options_.threads;
                g.wide = buildWideBvh(buildBvh(world, o), world);
                ++report.mergedBuilt;
            }
            groups_.push_back(std::move(g));
        }
    }
    // Only the entries left on their own walk their mesh's wide tree; a merged mesh's is
    // dropped, and collapsed again (milliseconds) should its instance leave the merge.
    for (std::uint32_t i = 0; i < entries_.size(); ++i) {
        SceneBlas& blas = blases_[entries_[i].mesh];
        if (merged[i])
            blas.wide = WideBvh{};
        else if (blas.wide.nodeCount() == 0 && !bvhIsEmpty(blas.bvh))
            blas.wide = buildWideBvh(blas.bvh, blas.triangles);
    }
    if (groups_.empty())
        return;
    std::vector<BvhReference> refs;
    for (std::uint32_t i = 0; i < entries_.size(); ++i)
        if (!merged[i]) {
            refs.push_back({entries_[i].boxMin, std::uint32_t(refs.size()), entries_[i].boxMax});
            cpuItems_.push_back(i);
        }
    for (std::uint32_t gi = 0; gi < groups_.size(); ++gi) {
        glm::vec3 lo(FLT_MAX), hi(-FLT_MAX);
        for (std::uint32_t i : groups_[gi].members) {
            lo = glm::min(lo, entries_[i].boxMin);
            hi = glm::max(hi, entries_[i].boxMax);
        }
        refs.push_back({lo, std::uint32_t(refs.size()), hi});
        cpuItems_.push_back(kMergedItem | gi);
    }
    cpuTlas_ = buildTopLevel(refs, options_.threads);
}

void SceneBvh::fillHit(std::uint32_t entry, std::uint32_t meshTriangle, const BvhHit& best, SceneBvhHit& hit) const
{
    const Entry& e = entries_[entry];
    const SceneBlas& blas = blases_[e.mesh];
    const std::uint32_t local = blas.primitiveOf[meshTriangle] - blas.firstPrimitive;
    hit.t = best.t;
    hit.u = best.u;
    hit.v = best.v;
    hit.instance = e.instance;
    hit.mesh = e.mesh;
    hit.primitive = blas.primitiveOf[meshTriangle];
    hit.triangle = meshTriangle - blas.firstTriangle[local];
    hit.meshTriangle = meshTriangle;
    hit.material = blas.materials[local];
    const BvhTriangle& tri = blas.triangles[meshTriangle];
    const glm::vec3 w0(e.world * glm::vec4(tri.v0, 1.0f)), w1(e.world * glm::vec4(tri.v1, 1.0f)),
        w2(e.world * glm::vec4(tri.v2, 1.0f));
    hit.position = w0 + best.u * (w1 - w0) + best.v * (w2 - w0);
    const glm::vec3 m = glm::max(glm::max(glm::abs(w0), glm::abs(w1)), glm::abs(w2));
    hit.positionScale = std::max({m.x, m.y, m.z});
    // In double: the cross product of large edges would overflow a float.
    const glm::dvec3 objectNormal =
        glm::cross(glm::dvec3(tri.v1) - glm::dvec3(tri.v0), glm::dvec3(tri.v2) - glm::dvec3(tri.v0));
    const glm::dvec3 worldNormal = glm::dmat3(e.toNormal) * objectNormal;
    const double length = glm::length(worldNormal);
    hit.normal = length > 0.0 ? glm::vec3(worldNormal / length) : glm::vec3(0.0f);
}

template <bool AnyHit, bool Counting>
bool SceneBvh::traverse(const BvhRay& ray, SceneBvhHit& hit, BvhTraversalStats* stats, const MeshMask* mask, bool in) const
{
    // The counting walk stays on the per-mesh layout the GPU traverses (its figures are the heat AOV's).
    const bool cpu = !Counting && !groups_.empty();
    const Bvh& top = cpu ? cpuTlas_ : tlas_;
    if (bvhIsEmpty(top) || !finite(ray.origin) || !finite(ray.direction) || std::isnan(ray.tMin))
        return false;
    const BvhBoxRay r = makeBoxRay(ray.origin, ray.direction, ray.tMin);
    const shared::GpuBvhNode* nodes = top.nodes.data();
    // The running nearest hit, shared by every BLAS query (t is world-space in all of them).
    BvhHit best;
    best.t = AnyHit ? ray.tMax : std::fmin(ray.tMax, hit.t);
    if (enterBox(nodes[0], r, best.t) == INFINITY)
        return false;
    const auto excluded = [&](std::uint32_t mesh) { return mask && (mesh < mask->size() && (*mask)[mesh] != 0) != in; };

    struct Pending
    {
        std::uint32_t node;
        float t;
    };
    Pending stack[Bvh::maxDepth];
    int sp = 0;
    std::uint32_t index = 0, bestEntry = ~0u, bestGroup = ~0u;
    // One instance through its inverse matrix. Not renormalised: a unit of t is the same length
    // in world space there. `wide`: the SIMD tree, else the binary one.
    const auto visitEntry = [&](std::uint32_t id, bool wide) {
        const Entry& e = entries_[id];
        const SceneBlas& blas = blases_[e.mesh];
        BvhRay local{glm::vec3(e.toObject * glm::vec4(ray.origin, 1.0f)), glm::mat3(e.toObject) * ray.direction, ray.tMin,
                     ray.tMax};
        if constexpr (AnyHit) {
            return wide ? lucent::intersectAny(blas.wide, local) : lucent::intersectAny(blas.bvh, blas.triangles, local);
        } else if constexpr (Counting) {
            if (lucent::intersectClosest(blas.bvh, blas.triangles, local, best, *stats)) {
                bestEntry = id;
                bestGroup = ~0u;
            }
        } else if (wide ? lucent::intersectClosest(blas.wide, local, best)
                        : lucent::intersectClosest(blas.bvh, blas.triangles, local, best)) {
            bestEntry = id;
            bestGroup = ~0u;
        }
        return false;
    };
    for (;;) {
        const shared::GpuBvhNode& n = nodes[index];
        if constexpr (Counting)
            ++stats->nodes;
        if (n.triangleCount > 0) {
            for (std::uint32_t k = 0; k < n.triangleCount; ++k) {
                const std::uint32_t ref = top.triangleRefs[n.firstChildOrTriangle + k];
                const std::uint32_t item = cpu ? cpuItems_[ref] : ref;
                if (!(item & kMergedItem)) {
                    if (excluded(entries_[item].mesh))
                        continue;
                    if (visitEntry(item, !Counting))
                        return true;
                    continue;
                }
                const std::uint32_t gi = item & ~kMergedItem;
                const MergedTree& g = groups_[gi];
                if (mask) {
                    std::size_t out = 0;
                    for (std::uint32_t mesh : g.meshes)
                        out += excluded(mesh) ? 1 : 0;
                    if (out == g.meshes.size())
                        continue;
                    if (out > 0) {
                        // A mask that splits the tree (not the see-through split it was built
                        // by): its members one by one, through their binary trees.
                        for (std::uint32_t m = 0; m < g.members.size(); ++m)
                            if (!excluded(g.meshes[m]) && visitEntry(g.members[m], false))
                                return true;
                        continue;
                    }
                }
                if constexpr (AnyHit) {
                    if (lucent::intersectAny(g.wide, ray))
                        return true;
                } else if (lucent::intersectClosest(g.wide, BvhRay{ray.origin, ray.direction, ray.tMin, ray.tMax}, best)) {
                    bestGroup = gi;
                    bestEntry = ~0u;
                }
            }
        } else {
            const std::uint32_t c = n.firstChildOrTriangle;
            float d0 = enterBox(nodes[c], r, best.t), d1 = enterBox(nodes[c + 1], r, best.t);
            std::uint32_t near = c, far = c + 1;
            if (d1 < d0) {
                std::swap(d0, d1);
                std::swap(near, far);
            }
            if (d0 != INFINITY) {
                if (d1 != INFINITY)
                    stack[sp++] = {far, d1};
                index = near;
                continue;
            }
        }
        bool more = false;
        while (sp > 0) {
            const Pending& p = stack[--sp];
            if (AnyHit || p.t <= best.t * kBvhFarScale) {
                index = p.node;
                more = true;
                break;
            }
        }
        if (!more)
            break;
    }
    if constexpr (!AnyHit) {
        if (bestGroup != ~0u) {
            const MergedTree& g = groups_[bestGroup];
            fillHit(g.members[g.memberOf[best.triangle]], g.meshTriangleOf[best.triangle], best, hit);
            return true;
        }
        if (bestEntry == ~0u)
            return false;
        fillHit(bestEntry, best.triangle, best, hit);
        return true;
    }
    return false;
}

bool SceneBvh::intersectClosest(const BvhRay& ray, SceneBvhHit& hit) const
{
    return traverse<false>(ray, hit);
}

bool SceneBvh::intersectClosest(const BvhRay& ray, SceneBvhHit& hit, BvhTraversalStats& stats) const
{
    return traverse<false, true>(ray, hit, &stats);
}

bool SceneBvh::intersectAny(const BvhRay& ray) const
{
    SceneBvhHit unused;
    return traverse<true>(ray, unused);
}

bool SceneBvh::intersectAny(const BvhRay& ray, const MeshMask& mask, bool in) const
{
    SceneBvhHit unused;
    return traverse<true>(ray, unused, nullptr, &mask, in);
}

bool SceneBvh::intersectClosest(const BvhRay& ray, SceneBvhHit& hit, const MeshMask& mask, bool in) const
{
    return traverse<false>(ray, hit, nullptr, &mask, in);
}

} // namespace lucent
