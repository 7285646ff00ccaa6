// buildWideBvh: the binary tree collapsed into 4- or 8-wide nodes, leaves copied into triangle groups.
#include "WideBvh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lucent {

namespace {

double halfArea(const shared::GpuBvhNode& n)
{
    const double x = double(n.max.x) - n.min.x, y = double(n.max.y) - n.min.y, z = double(n.max.z) - n.min.z;
    return x * y + y * z + z * x;
}

template <int N>
class WideBvhCollapser
{
public:
    WideBvhCollapser(const Bvh& bvh, std::span<const BvhTriangle> triangles, WideBvh& out,
                     std::vector<WideBvhNode<N>, CacheLineAllocator<WideBvhNode<N>>>& nodes,
                     std::vector<WideTriangleGroup<N>, CacheLineAllocator<WideTriangleGroup<N>>>& groups)
        : bvh_(bvh), triangles_(triangles), out_(out), nodes_(nodes), groups_(groups),
          subtreeRefs_(bvh.nodes.size(), 0), cost_(bvh.nodes.size() * N), slotSplit_(bvh.nodes.size() * N),
          split_(bvh.nodes.size()), asLeaf_(bvh.nodes.size())
    {
        countRefs(0);
        computeCosts(0);
    }

    /// A wide node for the binary node `index` (a leaf becomes a node with one leaf child, so the
    /// root is always a node); returns its index.
    std::uint32_t node(std::uint32_t index, std::uint32_t depth)
    {
        out_.depth = std::max(out_.depth, depth);
        const std::uint32_t self = newNode();
        const shared::GpuBvhNode& n = bvh_.nodes[index];
        std::uint32_t children[N];
        int count = 0;
        if (n.triangleCount > 0) {
            children[count++] = index;
        } else {
            const int k = split_[index];
            collect(n.firstChildOrTriangle, k, children, count);
            collect(n.firstChildOrTriangle + 1, N - k, children, count);
        }
        for (int i = 0; i < count; ++i) {
            const shared::GpuBvhNode& c = bvh_.nodes[children[i]];
            setBox(self, i, c.min, c.max);
            std::uint32_t ref;
            if (c.triangleCount > 0) {
                ref = leaf(std::span(bvh_.triangleRefs).subspan(c.firstChildOrTriangle, c.triangleCount), c, depth + 1);
            } else if (asLeaf_[children[i]]) {
                std::vector<std::uint32_t> refs;
                gatherRefs(children[i], refs);
                std::sort(refs.begin(), refs.end()); // pre-split copies of one triangle once
                refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
                ref = leaf(refs, c, depth + 1);
            } else {
                ref = node(children[i], depth + 1);
            }
            nodes_[self].child[i] = ref; // by index: the recursion may have moved the array
        }
        return self;
    }

private:
    // The collapse minimises the SAH cost of the wide tree (the dynamic programme of Ylitie,
    // Karras and Laine, "Efficient incoherent ray traversal on GPUs through compressed wide
    // BVHs", 2017): cost(n, i) is the least cost of the subtree under binary node n spread over
    // at most i slots of its parent; one slot holds n as a leaf or as a wide node of its own,
    // more slots split n's two children between them. Rays enter a box in proportion to its
    // area; a wide node costs one slab test, a leaf one triangle test per group, and entering
    // either (a child of the node above) costs kChildCost.
    static constexpr float kNodeCost = 1.0f;
    /// An N-wide watertight test costs about as much as a node's slab test and child ordering.
    static constexpr float kGroupCost = 1.0f;
    /// Taking a child: ordering it, the stack push and pop, and fetching new memory. Against 0,
    /// fewer and fuller nodes and leaves, which measured 0-3% faster.
    static constexpr float kChildCost = 0.6f;
    /// Subtrees of at most this many references may become one leaf (binary leaves always do).
    static constexpr std::uint32_t kMaxMergedRefs = 4 * N;

    float& cost(std::uint32_t index, int slots) { return cost_[std::size_t(index) * N + std::size_t(slots - 1)]; }

    void computeCosts(std::uint32_t index)
    {
        const shared::GpuBvhNode& n = bvh_.nodes[index];
        const float area = float(halfArea(n));
        std::uint32_t refs = subtreeRefs_[index];
        if (n.triangleCount == 0 && refs <= kMaxMergedRefs) {
            // A merged leaf holds pre-split copies of one triangle once.
            scratch_.clear();
            gatherRefs(index, scratch_);
            std::sort(scratch_.begin(), scratch_.end());
            refs = std::uint32_t(std::unique(scratch_.begin(), scratch_.end()) - scratch_.begin());
        }
        const float leafCost = area * (kChildCost + kGroupCost * float((refs + N - 1) / N));
        if (n.triangleCount > 0) {
            asLeaf_[index] = 1;
            for (int i = 1; i <= N; ++i)
                cost(index, i) = leafCost;
            return;
        }
        const std::uint32_t l = n.firstChildOrTriangle, r = l + 1;
        computeCosts(l);
        computeCosts(r);
        // distribute(j): both children over j slots, the best split stored for j >= 2.
        float distribute[N + 1];
        for (int j = 2; j <= N; ++j) {
            float best = INFINITY;
            int bestK = 1;
            for (int k = 1; k < j; ++k) {
                const float c = cost(l, k) + cost(r, j - k);
                if (c < best) {
                    best = c;
                    bestK = k;
                }
            }
            distribute[j] = best;
            slotSplit_[std::size_t(index) * N + std::size_t(j - 1)] = std::uint8_t(bestK);
        }
        split_[index] = slotSplit_[std::size_t(index) * N + std::size_t(N - 1)];
        const float internal = area * (kChildCost + kNodeCost) + distribute[N];
        const bool leafAllowed = subtreeRefs_[index] <= kMaxMergedRefs;
        asLeaf_[index] = leafAllowed && leafCost <= internal;
        cost(index, 1) = asLeaf_[index] ? leafCost : internal;
        for (int j = 2; j <= N; ++j) {
            if (distribute[j] < cost(index, j - 1)) {
                cost(index, j) = distribute[j];
            } else {
                cost(index, j) = cost(index, j - 1);
                slotSplit_[std::size_t(index) * N + std::size_t(j - 1)] = 0; // fewer slots do as well
            }
        }
    }

    /// Appends the wide children binary node `index` becomes in at most `slots` slots.
    void collect(std::uint32_t index, int slots, std::uint32_t* children, int& count) const
    {
        while (slots > 1 && slotSplit_[std::size_t(index) * N + std::size_t(slots - 1)] == 0)
            --slots;
        if (slots == 1) {
            children[count++] = index;
            return;
        }
        const int k = slotSplit_[std::size_t(index) * N + std::size_t(slots - 1)];
        const std::uint32_t l = bvh_.nodes[index].firstChildOrTriangle;
        collect(l, k, children, count);
        collect(l + 1, slots - k, children, count);
    }

    std::uint32_t countRefs(std::uint32_t index)
    {
        const shared::GpuBvhNode& n = bvh_.nodes[index];
        const std::uint32_t c = n.firstChildOrTriangle;
        return subtreeRefs_[index] = n.triangleCount > 0 ? n.triangleCount : countRefs(c) + countRefs(c + 1);
    }

    void gatherRefs(std::uint32_t index, std::vector<std::uint32_t>& refs) const
    {
        const shared::GpuBvhNode& n = bvh_.nodes[index];
        if (n.triangleCount > 0) {
            refs.insert(refs.end(), bvh_.triangleRefs.begin() + n.firstChildOrTriangle,
                        bvh_.triangleRefs.begin() + n.firstChildOrTriangle + n.triangleCount);
            return;
        }
        gatherRefs(n.firstChildOrTriangle, refs);
        gatherRefs(n.firstChildOrTriangle + 1, refs);
    }

    std::uint32_t newNode()
    {
        WideBvhNode<N> n{};
        for (int lane = 0; lane < N; ++lane)
            for (int axis = 0; axis < 3; ++axis) {
                n.bounds[axis][lane] = INFINITY;
                n.bounds[3 + axis][lane] = -INFINITY;
            }
        nodes_.push_back(n);
        return std::uint32_t(nodes_.size() - 1);
    }

    void setBox(std::uint32_t node, int lane, glm::vec3 min, glm::vec3 max)
    {
        for (int axis = 0; axis < 3; ++axis) {
            nodes_[node].bounds[axis][lane] = min[axis];
            nodes_[node].bounds[3 + axis][lane] = max[axis];
        }
    }

    /// The leaf reference for these triangle references; more than kMaxLeafGroups groups go
    /// under a node of their own whose children share the leaf's box.
    std::uint32_t leaf(std::span<const std::uint32_t> refs, const shared::GpuBvhNode& box, std::uint32_t depth)
    {
        const std::size_t groupCount = (refs.size() + N - 1) / N;
        if (groupCount > WideBvh::kMaxLeafGroups) {
            out_.depth = std::max(out_.depth, depth);
            const std::uint32_t self = newNode();
            const std::size_t part = (groupCount + N - 1) / N * N; // references per child, whole groups
            for (int i = 0; i < N && std::size_t(i) * part < refs.size(); ++i) {
                setBox(self, i, box.min, box.max);
                const std::size_t begin = std::size_t(i) * part;
                const std::uint32_t ref = leaf(refs.subspan(begin, std::min(part, refs.size() - begin)), box, depth + 1);
                nodes_[self].child[i] = ref;
            }
            return self;
        }
        const std::size_t first = groups_.size();
        if (first + groupCount > (WideBvh::kLeafBit >> WideBvh::kGroupShift))
            throw std::length_error("buildWideBvh: too many triangles for the leaf encoding");
        for (std::size_t g = 0; g < groupCount; ++g) {
            WideTriangleGroup<N> group;
            for (auto& row : group.v)
                std::fill(std::begin(row), std::end(row), NAN);
            for (int lane = 0; lane < N; ++lane) {
                const std::size_t k = g * N + std::size_t(lane);
                const std::uint32_t id = k < refs.size() ? refs[k] : ~0u;
                out_.triangle.push_back(id);
                if (id == ~0u)
                    continue;
                const float* p = &triangles_[id].v0.x;
                for (int c = 0; c < 9; ++c)
                    group.v[c][lane] = p[c];
            }
            groups_.push_back(group);
        }
        return WideBvh::kLeafBit | std::uint32_t(first) << WideBvh::kGroupShift | std::uint32_t(groupCount);
    }

    const Bvh& bvh_;
    std::span<const BvhTriangle> triangles_;
    WideBvh& out_;
    std::vector<WideBvhNode<N>, CacheLineAllocator<WideBvhNode<N>>>& nodes_;
    std::vector<WideTriangleGroup<N>, CacheLineAllocator<WideTriangleGroup<N>>>& groups_;
    std::vector<std::uint32_t> subtreeRefs_; ///< references under each binary node, copies counted
    std::vector<float> cost_;                ///< cost(n, slots), N per binary node
    /// Per binary node and slot count j >= 2: the slots its left child gets, 0 where j - 1 slots do as well.
    std::vector<std::uint8_t> slotSplit_;
    std::vector<std::uint8_t> split_;  ///< the left child's slots when the node opens into all N
    std::vector<std::uint8_t> asLeaf_; ///< the node, given one slot, is a leaf
    std::vector<std::uint32_t> scratch_;
};

} // namespace

int wideBvhNativeWidth()
{
#if (defined(__x86_64__) || defined(__i386__)) && defined(__GNUC__)
    static const int width = __builtin_cpu_supports("avx2") ? 8 : 4;
    return width;
#else
    return 4;
#endif
}

WideBvh buildWideBvh(const Bvh& bvh, std::span<const BvhTriangle> triangles, int width)
{
    WideBvh out;
    out.width = width == 0 ? wideBvhNativeWidth() : width;
    if (out.width != 4 && out.width != 8)
        throw std::invalid_argument("buildWideBvh: width must be 4 or 8");
    if (out.width > wideBvhNativeWidth())
        throw std::invalid_argument("buildWideBvh: this CPU cannot traverse 8-wide nodes (no AVX2)");
    // An empty tree's root is interior with child index 0 (see buildBvh).
    if (bvh.nodes.empty() || (bvh.nodes[0].triangleCount == 0 && bvh.nodes[0].firstChildOrTriangle == 0))
        return out;
    out.triangle.reserve(bvh.triangleRefs.size() * 2 + 8);
    if (out.width == 8) {
        out.nodes8.reserve(bvh.nodes.size() / 6 + 1);
        out.groups8.reserve(bvh.triangleRefs.size() / 4 + 1);
        WideBvhCollapser<8>(bvh, triangles, out, out.nodes8, out.groups8).node(0, 0);
    } else {
        out.nodes4.reserve(bvh.nodes.size() / 3 + 1);
        out.groups4.reserve(bvh.triangleRefs.size() / 2 + 1);
        WideBvhCollapser<4>(bvh, triangles, out, out.nodes4, out.groups4).node(0, 0);
    }
    if (out.depth > WideBvh::kMaxDepth)
        throw std::length_error("buildWideBvh: leaves too large for the traversal stack");
    return out;
}

} // namespace lucent
