#include "BvhReinsertionOptimizer.h"

#include "BvhBox.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace lucent {
namespace {

constexpr std::int32_t kNone = -1;

/// The tree with parent links, so subtrees can be unlinked and relinked in place.
struct LinkedNode
{
    BvhBox box;
    std::int32_t parent = kNone;
    std::int32_t child[2] = {kNone, kNone};
    std::uint32_t first = 0, count = 0; ///< leaf: its range of the input's triangleRefs
    bool leaf() const { return count > 0; }
};

class LinkedTree
{
public:
    explicit LinkedTree(const Bvh& bvh)
    {
        nodes_.reserve(bvh.nodes.size());
        // (input index, parent in nodes_, which child of it)
        std::vector<std::pair<std::uint32_t, std::pair<std::int32_t, int>>> stack{{0u, {kNone, 0}}};
        while (!stack.empty()) {
            auto [from, link] = stack.back();
            stack.pop_back();
            const shared::GpuBvhNode& in = bvh.nodes[from];
            const std::int32_t self = std::int32_t(nodes_.size());
            LinkedNode n;
            n.box.min = in.min;
            n.box.max = in.max;
            n.parent = link.first;
            n.first = in.firstChildOrTriangle;
            n.count = in.triangleCount;
            nodes_.push_back(n);
            if (link.first != kNone)
                nodes_[std::size_t(link.first)].child[link.second] = self;
            if (in.triangleCount == 0) {
                stack.push_back({in.firstChildOrTriangle + 1, {self, 1}});
                stack.push_back({in.firstChildOrTriangle, {self, 0}});
            }
        }
    }

    std::size_t size() const { return nodes_.size(); }
    const LinkedNode& operator[](std::int32_t i) const { return nodes_[std::size_t(i)]; }

    double interiorArea() const
    {
        double sum = 0;
        for (const LinkedNode& n : nodes_)
            if (!n.leaf())
                sum += n.box.halfArea();
        return sum;
    }

    /// Takes `n` out and puts it where the interior area grows least; true when that is not
    /// where it was.
    bool reinsert(std::int32_t n)
    {
        const std::int32_t parent = nodes_[std::size_t(n)].parent;
        if (parent == kNone || nodes_[std::size_t(parent)].parent == kNone)
            return false; // the root and its children stay: too little to gain, special cases
        const std::int32_t sibling = other(parent, n);
        const std::int32_t grand = nodes_[std::size_t(parent)].parent;
        replaceChild(grand, parent, sibling);
        refitUpFrom(grand);

        const std::int32_t target = bestSibling(n);
        // `parent` is free now: it becomes the new parent of `target` and `n`.
        const std::int32_t above = nodes_[std::size_t(target)].parent;
        LinkedNode& p = nodes_[std::size_t(parent)];
        p.parent = above;
        p.child[0] = target;
        p.child[1] = n;
        if (above == kNone)
            root_ = parent;
        else
            replaceChild(above, target, parent);
        nodes_[std::size_t(target)].parent = parent;
        nodes_[std::size_t(n)].parent = parent;
        refitUpFrom(parent);
        return target != sibling;
    }

    std::int32_t root() const { return root_; }

    /// Back to the GPU layout in depth-first order (left subtrees first), leaves' references
    /// copied in the same order.
    Bvh toBvh(const Bvh& input) const
    {
        Bvh out;
        out.nodes.reserve(input.nodes.size());
        out.nodes.resize(2);
        out.triangleRefs.reserve(input.triangleRefs.size());
        std::vector<std::pair<std::int32_t, std::uint32_t>> stack{{root_, 0u}};
        while (!stack.empty()) {
            auto [from, to] = stack.back();
            stack.pop_back();
            const LinkedNode& in = nodes_[std::size_t(from)];
            out.nodes[to].min = in.box.min;
            out.nodes[to].max = in.box.max;
            if (in.leaf()) {
                out.nodes[to].firstChildOrTriangle = std::uint32_t(out.triangleRefs.size());
                out.nodes[to].triangleCount = in.count;
                out.triangleRefs.insert(out.triangleRefs.end(), input.triangleRefs.begin() + in.first,
                                        input.triangleRefs.begin() + in.first + in.count);
                continue;
            }
            const std::uint32_t pair = std::uint32_t(out.nodes.size());
            out.nodes[to].firstChildOrTriangle = pair;
            out.nodes[to].triangleCount = 0;
            out.nodes.resize(pair + 2);
            stack.push_back({in.child[1], pair + 1});
            stack.push_back({in.child[0], pair});
        }
        return out;
    }

    std::uint32_t depth() const
    {
        std::uint32_t deepest = 0;
        std::vector<std::pair<std::int32_t, std::uint32_t>> stack{{root_, 1u}};
        while (!stack.empty()) {
            auto [n, d] = stack.back();
            stack.pop_back();
            deepest = std::max(deepest, d);
            if (!nodes_[std::size_t(n)].leaf())
                for (std::int32_t c : nodes_[std::size_t(n)].child)
                    stack.push_back({c, d + 1});
        }
        return deepest;
    }

private:
    std::int32_t other(std::int32_t parent, std::int32_t child) const
    {
        const LinkedNode& p = nodes_[std::size_t(parent)];
        return p.child[0] == child ? p.child[1] : p.child[0];
    }

    void replaceChild(std::int32_t parent, std::int32_t from, std::int32_t to)
    {
        LinkedNode& p = nodes_[std::size_t(parent)];
        p.child[p.child[0] == from ? 0 : 1] = to;
        nodes_[std::size_t(to)].parent = parent;
    }

    void refitUpFrom(std::int32_t n)
    {
        for (; n != kNone; n = nodes_[std::size_t(n)].parent) {
            LinkedNode& node = nodes_[std::size_t(n)];
            BvhBox box = nodes_[std::size_t(node.child[0])].box;
            box.grow(nodes_[std::size_t(node.child[1])].box);
            node.box = box;
        }
    }

    static double unionArea(const BvhBox& a, const BvhBox& b)
    {
        BvhBox u = a;
        u.grow(b);
        return u.halfArea();
    }

    /// Branch and bound over the tree without `n`: placing `n` beside X costs the new parent's
    /// area, area(X + n), plus what every ancestor of X grows by (the induced cost). A subtree
    /// is skipped once its induced cost plus area(n), a lower bound for anything below, cannot
    /// beat the best found. Ties go to the lower node index, so the result is deterministic.
    std::int32_t bestSibling(std::int32_t n)
    {
        const BvhBox& box = nodes_[std::size_t(n)].box;
        const double own = box.halfArea();
        using Entry = std::pair<double, std::int32_t>; // (induced cost, node)
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        open.push({0.0, root_});
        double best = std::numeric_limits<double>::infinity();
        std::int32_t bestNode = root_;
        while (!open.empty()) {
            auto [induced, x] = open.top();
            open.pop();
            if (induced + own >= best)
                break;
            const LinkedNode& node = nodes_[std::size_t(x)];
            const double direct = unionArea(node.box, box);
            if (induced + direct < best) {
                best = induced + direct;
                bestNode = x;
            }
            if (node.leaf())
                continue;
            const double below = induced + direct - node.box.halfArea();
            if (below + own < best)
                for (std::int32_t c : node.child)
                    open.push({below, c});
        }
        return bestNode;
    }

    std::vector<LinkedNode> nodes_;
    std::int32_t root_ = 0;
};

} // namespace

Bvh optimizeByReinsertion(const Bvh& bvh, const BvhReinsertionOptions& options, BvhReinsertionReport* report)
{
    if (report)
        *report = {};
    if (bvh.nodes.size() < 4 || bvh.nodes[0].triangleCount > 0)
        return bvh;
    LinkedTree tree(bvh);
    const double rootArea = std::max(tree[tree.root()].box.halfArea(), 1e-300);
    const double before = tree.interiorArea();
    double area = before;
    BvhReinsertionReport r;
    r.interiorAreaBefore = before / rootArea;
    const std::size_t perPass = std::max<std::size_t>(1, std::size_t(double(tree.size()) * options.candidateFraction));
    std::vector<std::int32_t> order(tree.size());
    for (int pass = 0; pass < options.maxPasses; ++pass) {
        // The biggest boxes first: they are where a misplaced subtree costs most.
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = std::int32_t(i);
        std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(std::min(perPass, order.size())), order.end(),
                          [&](std::int32_t a, std::int32_t b) {
                              const double sa = tree[a].box.halfArea(), sb = tree[b].box.halfArea();
                              return sa != sb ? sa > sb : a < b;
                          });
        for (std::size_t k = 0; k < perPass && k < order.size(); ++k)
            r.moves += tree.reinsert(order[k]) ? 1 : 0;
        ++r.passes;
        const double now = tree.interiorArea();
        const bool done = area - now < options.minPassGain * area;
        area = now;
        if (done)
            break;
    }
    r.interiorAreaAfter = area / rootArea;
    if (report)
        *report = r;
    if (tree.depth() + 4 >= Bvh::maxDepth || !(area <= before))
        return bvh;
    return tree.toBvh(bvh);
}

} // namespace lucent
