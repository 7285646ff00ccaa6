#include "EmbreeBvhBuilder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace lucent {

namespace {

/// The tree as Embree's callbacks make it, in its thread-local memory.
struct BuildNode
{
    bool leaf;
};

struct BuildInner : BuildNode
{
    unsigned count; // 2 with maxBranchingFactor 2; 1 is tolerated (the node stands for its child)
    BuildNode* children[2];
    RTCBounds bounds[2];
};

struct BuildLeaf : BuildNode
{
    RTCBounds bounds;
    std::uint32_t count;
    std::uint32_t* triangles;
};

struct BuildContext
{
    std::span<const BvhTriangle> triangles;
};

void* createInner(RTCThreadLocalAllocator alloc, unsigned int childCount, void*)
{
    auto* n = static_cast<BuildInner*>(rtcThreadLocalAlloc(alloc, sizeof(BuildInner), 16));
    n->leaf = false;
    n->count = std::min(childCount, 2u);
    n->children[0] = n->children[1] = nullptr;
    return n;
}

void setChildren(void* node, void** children, unsigned int childCount, void*)
{
    auto* n = static_cast<BuildInner*>(node);
    for (unsigned i = 0; i < std::min(childCount, 2u); ++i)
        n->children[i] = static_cast<BuildNode*>(children[i]);
}

void setBounds(void* node, const RTCBounds** bounds, unsigned int childCount, void*)
{
    auto* n = static_cast<BuildInner*>(node);
    for (unsigned i = 0; i < std::min(childCount, 2u); ++i)
        n->bounds[i] = *bounds[i];
}

void* createLeaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count, void*)
{
    auto* n = static_cast<BuildLeaf*>(rtcThreadLocalAlloc(alloc, sizeof(BuildLeaf), 16));
    n->leaf = true;
    n->triangles = static_cast<std::uint32_t*>(rtcThreadLocalAlloc(alloc, count * sizeof(std::uint32_t), 4));
    RTCBounds b{INFINITY, INFINITY, INFINITY, 0, -INFINITY, -INFINITY, -INFINITY, 0};
    for (size_t i = 0; i < count; ++i) {
        n->triangles[i] = prims[i].primID;
        b.lower_x = std::min(b.lower_x, prims[i].lower_x);
        b.lower_y = std::min(b.lower_y, prims[i].lower_y);
        b.lower_z = std::min(b.lower_z, prims[i].lower_z);
        b.upper_x = std::max(b.upper_x, prims[i].upper_x);
        b.upper_y = std::max(b.upper_y, prims[i].upper_y);
        b.upper_z = std::max(b.upper_z, prims[i].upper_z);
    }
    // Two fragments of one split triangle may land in one leaf: list it once.
    std::sort(n->triangles, n->triangles + count);
    n->count = std::uint32_t(std::unique(n->triangles, n->triangles + count) - n->triangles);
    n->bounds = b;
    return n;
}

/// Bounds of each side of triangle `primID` cut at the plane, within the fragment's box: the
/// vertices on each side plus the edges' crossings of the plane, intersected with the box (the
/// splitter Embree uses for its own triangles; the callback runs for every binned fragment, so
/// it must be as cheap as Embree's, or its build time would be ours to blame).
void splitPrimitive(const RTCBuildPrimitive* prim, unsigned int dim, float position, RTCBounds* left,
                    RTCBounds* right, void* user)
{
    const auto* ctx = static_cast<const BuildContext*>(user);
    const BvhTriangle& t = ctx->triangles[prim->primID];
    const glm::vec3 v[3] = {t.v0, t.v1, t.v2};
    glm::vec3 llo(INFINITY), lhi(-INFINITY), rlo(INFINITY), rhi(-INFINITY);
    for (int i = 0; i < 3; ++i) {
        const glm::vec3& a = v[i];
        const glm::vec3& b = v[(i + 1) % 3];
        if (a[dim] <= position) {
            llo = glm::min(llo, a);
            lhi = glm::max(lhi, a);
        }
        if (a[dim] >= position) {
            rlo = glm::min(rlo, a);
            rhi = glm::max(rhi, a);
        }
        if ((a[dim] < position && b[dim] > position) || (a[dim] > position && b[dim] < position)) {
            glm::vec3 p = a + (b - a) * ((position - a[dim]) / (b[dim] - a[dim]));
            p[dim] = position;
            llo = glm::min(llo, p);
            lhi = glm::max(lhi, p);
            rlo = glm::min(rlo, p);
            rhi = glm::max(rhi, p);
        }
    }
    const glm::vec3 lo(prim->lower_x, prim->lower_y, prim->lower_z), hi(prim->upper_x, prim->upper_y, prim->upper_z);
    glm::vec3 lmax = glm::min(lhi, hi), rmin = glm::max(rlo, lo);
    lmax[dim] = std::min(lmax[dim], position);
    rmin[dim] = std::max(rmin[dim], position);
    const glm::vec3 lmin = glm::max(llo, lo), rmax = glm::min(rhi, hi);
    *left = RTCBounds{lmin.x, lmin.y, lmin.z, 0.0f, lmax.x, lmax.y, lmax.z, 0.0f};
    *right = RTCBounds{rmin.x, rmin.y, rmin.z, 0.0f, rmax.x, rmax.y, rmax.z, 0.0f};
}

shared::GpuBvhNode toNode(const RTCBounds& b)
{
    return shared::GpuBvhNode{glm::vec3(b.lower_x, b.lower_y, b.lower_z), 0u, glm::vec3(b.upper_x, b.upper_y, b.upper_z), 0u};
}

RTCBounds merged(const RTCBounds& a, const RTCBounds& b)
{
    return RTCBounds{std::min(a.lower_x, b.lower_x), std::min(a.lower_y, b.lower_y), std::min(a.lower_z, b.lower_z), 0,
                     std::max(a.upper_x, b.upper_x), std::max(a.upper_y, b.upper_y), std::max(a.upper_z, b.upper_z), 0};
}

/// Copies Embree's tree into the GpuBvhNode layout: root at 0, padding at 1, each interior
/// node's children allocated as an adjacent pair.
Bvh flatten(const BuildNode* root)
{
    Bvh bvh;
    if (!root) {
        bvh.nodes.push_back({glm::vec3(INFINITY), 0u, glm::vec3(-INFINITY), 0u});
        bvh.nodes.push_back({glm::vec3(0.0f), 0u, glm::vec3(0.0f), 0u});
        return bvh;
    }
    RTCBounds rootBounds;
    if (root->leaf) {
        rootBounds = static_cast<const BuildLeaf*>(root)->bounds;
    } else {
        const auto* inner = static_cast<const BuildInner*>(root);
        rootBounds = inner->count == 2 ? merged(inner->bounds[0], inner->bounds[1]) : inner->bounds[0];
    }
    bvh.nodes.push_back(toNode(rootBounds));
    bvh.nodes.push_back({glm::vec3(0.0f), 0u, glm::vec3(0.0f), 0u});
    std::vector<std::pair<const BuildNode*, std::uint32_t>> stack{{root, 0u}};
    while (!stack.empty()) {
        auto [node, index] = stack.back();
        stack.pop_back();
        if (node->leaf) {
            const auto* leaf = static_cast<const BuildLeaf*>(node);
            bvh.nodes[index].firstChildOrTriangle = std::uint32_t(bvh.triangleRefs.size());
            bvh.nodes[index].triangleCount = leaf->count;
            bvh.triangleRefs.insert(bvh.triangleRefs.end(), leaf->triangles, leaf->triangles + leaf->count);
            continue;
        }
        const auto* inner = static_cast<const BuildInner*>(node);
        if (inner->count == 1) {
            bvh.nodes[index].min = toNode(inner->bounds[0]).min;
            bvh.nodes[index].max = toNode(inner->bounds[0]).max;
            stack.push_back({inner->children[0], index});
            continue;
        }
        const std::uint32_t first = std::uint32_t(bvh.nodes.size());
        bvh.nodes[index].firstChildOrTriangle = first;
        bvh.nodes[index].triangleCount = 0;
        bvh.nodes.push_back(toNode(inner->bounds[0]));
        bvh.nodes.push_back(toNode(inner->bounds[1]));
        stack.push_back({inner->children[1], first + 1});
        stack.push_back({inner->children[0], first});
    }
    return bvh;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

Bvh EmbreeBvhBuilder::build(std::span<const BvhTriangle> triangles, const EmbreeBuildSettings& settings,
                            double* milliseconds) const
{
    std::vector<RTCBuildPrimitive> prims;
    const bool splits = settings.quality == RTC_BUILD_QUALITY_HIGH;
    prims.reserve(triangles.size() + (splits ? std::size_t(std::ceil(settings.splitBudget * triangles.size())) : 0));
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const BvhTriangle& t = triangles[i];
        if (!finite(t.v0) || !finite(t.v1) || !finite(t.v2))
            continue;
        const glm::vec3 lo = glm::min(t.v0, glm::min(t.v1, t.v2)), hi = glm::max(t.v0, glm::max(t.v1, t.v2));
        prims.push_back(RTCBuildPrimitive{lo.x, lo.y, lo.z, 0u, hi.x, hi.y, hi.z, std::uint32_t(i)});
    }
    BuildContext ctx{triangles};
    RTCBVH handle = rtcNewBVH(device_);
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.buildQuality = settings.quality;
    args.maxBranchingFactor = 2;
    args.maxDepth = Bvh::maxDepth; // our traversal's stack bound, which our builders keep too
    args.sahBlockSize = 1;
    args.minLeafSize = 1;
    args.maxLeafSize = settings.maxLeafTriangles;
    args.traversalCost = settings.traversalCost;
    args.intersectionCost = settings.triangleCost;
    args.bvh = handle;
    args.primitives = prims.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = prims.capacity();
    args.createNode = createInner;
    args.setNodeChildren = setChildren;
    args.setNodeBounds = setBounds;
    args.createLeaf = createLeaf;
    args.splitPrimitive = splits ? splitPrimitive : nullptr;
    args.userPtr = &ctx;

    const auto start = std::chrono::steady_clock::now();
    const auto* root = prims.empty() ? nullptr : static_cast<const BuildNode*>(rtcBuildBVH(&args));
    Bvh bvh = flatten(root);
    *milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    rtcReleaseBVH(handle);
    if (!prims.empty() && !root)
        throw std::runtime_error("rtcBuildBVH failed: " + std::to_string(int(rtcGetDeviceError(device_))));
    return bvh;
}

} // namespace lucent
