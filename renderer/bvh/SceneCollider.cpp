#include "SceneCollider.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace lucent {
namespace {

bool boxesOverlap(const glm::vec3& aLo, const glm::vec3& aHi, const glm::vec3& bLo, const glm::vec3& bHi)
{
    return aLo.x <= bHi.x && bLo.x <= aHi.x && aLo.y <= bHi.y && bLo.y <= aHi.y && aLo.z <= bHi.z && bLo.z <= aHi.z;
}

/// The box around a box's eight corners after `m` (an affine map).
void transformBox(const glm::mat4& m, const glm::vec3& lo, const glm::vec3& hi, glm::vec3& outLo, glm::vec3& outHi)
{
    // Arvo's method: each output axis gathers the min/max of the matrix terms times the extents.
    outLo = outHi = glm::vec3(m[3]);
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) {
            const float a = m[col][row] * lo[col], b = m[col][row] * hi[col];
            outLo[row] += std::min(a, b);
            outHi[row] += std::max(a, b);
        }
}

/// Visits the leaves of `bvh` whose boxes overlap [lo, hi].
template <class Visit>
void overlapLeaves(const Bvh& bvh, const glm::vec3& lo, const glm::vec3& hi, Visit&& visit)
{
    if (bvh.nodes.empty())
        return;
    std::uint32_t stack[Bvh::maxDepth + 2];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const shared::GpuBvhNode& n = bvh.nodes[stack[--top]];
        if (!boxesOverlap(n.min, n.max, lo, hi))
            continue;
        if (n.triangleCount > 0) {
            for (std::uint32_t k = 0; k < n.triangleCount; ++k)
                visit(bvh.triangleRefs[n.firstChildOrTriangle + k]);
        } else if (top + 2 <= int(Bvh::maxDepth + 2)) {
            stack[top++] = n.firstChildOrTriangle + 1;
            stack[top++] = n.firstChildOrTriangle;
        }
    }
}

} // namespace

glm::vec3 closestPointOnTriangle(const glm::vec3& p, const BvhTriangle& t)
{
    const glm::vec3 a = t.v0, b = t.v1, c = t.v2;
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0f && d2 <= 0.0f)
        return a;
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0f && d4 <= d3)
        return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f)
        return a + ab * (d1 / (d1 - d3));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0f && d5 <= d6)
        return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f)
        return a + ac * (d2 / (d2 - d6));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const float sum = va + vb + vc;
    if (!(std::abs(sum) > 0.0f)) // degenerate (zero area): the nearest of its edges' ends
        return glm::distance(p, a) < glm::distance(p, b) ? (glm::distance(p, a) < glm::distance(p, c) ? a : c)
                                                         : (glm::distance(p, b) < glm::distance(p, c) ? b : c);
    const float v = vb / sum, w = vc / sum;
    return a + ab * v + ac * w;
}

void SceneCollider::overlapBox(const glm::vec3& lo, const glm::vec3& hi,
                               const std::function<void(const BvhTriangle& world)>& visit) const
{
    const std::span<const std::uint32_t> entries = bvh_.tlasInstances();
    overlapLeaves(bvh_.tlas(), lo, hi, [&](std::uint32_t entry) {
        if (entry >= entries.size() || entries[entry] >= scene_.instances.size())
            return;
        const RenderInstance& inst = scene_.instances[entries[entry]];
        if (inst.mesh >= bvh_.blases().size())
            return;
        const SceneBlas& blas = bvh_.blases()[inst.mesh];
        if (!blas.built)
            return;
        glm::vec3 objLo, objHi;
        transformBox(glm::inverse(inst.world), lo, hi, objLo, objHi);
        // Pre-splitting lists a triangle in several leaves: each is visited once.
        std::vector<std::uint32_t> hits;
        overlapLeaves(blas.bvh, objLo, objHi, [&](std::uint32_t tri) { hits.push_back(tri); });
        std::sort(hits.begin(), hits.end());
        hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
        for (std::uint32_t tri : hits) {
            if (tri >= blas.triangles.size())
                continue;
            const BvhTriangle& t = blas.triangles[tri];
            const BvhTriangle world{glm::vec3(inst.world * glm::vec4(t.v0, 1.0f)),
                                    glm::vec3(inst.world * glm::vec4(t.v1, 1.0f)),
                                    glm::vec3(inst.world * glm::vec4(t.v2, 1.0f))};
            if (boxesOverlap(glm::min(world.v0, glm::min(world.v1, world.v2)),
                             glm::max(world.v0, glm::max(world.v1, world.v2)), lo, hi))
                visit(world);
        }
    });
}

bool SceneCollider::overlapsSphere(const glm::vec3& center, float radius) const
{
    bool touching = false;
    overlapBox(center - radius, center + radius, [&](const BvhTriangle& t) {
        touching |= glm::distance(closestPointOnTriangle(center, t), center) < radius;
    });
    return touching;
}

bool SceneCollider::resolve(glm::vec3& center, float radius, const glm::vec3& motion) const
{
    std::vector<BvhTriangle> near;
    overlapBox(center - radius, center + radius, [&](const BvhTriangle& t) { near.push_back(t); });
    bool touched = false;
    // The deepest overlap first, then look again: a flat face split into two triangles pushes
    // straight out through the triangle that holds the centre's projection, after which its
    // twin's shared edge is a radius away. (Pushing from the twin first would push along the
    // diagonal, drifting the sphere sideways.) Corners settle in a few rounds.
    for (int round = 0; round < 16; ++round) {
        float nearest = radius;
        glm::vec3 q{0.0f};
        const BvhTriangle* deepest = nullptr;
        for (const BvhTriangle& t : near) {
            const glm::vec3 p = closestPointOnTriangle(center, t);
            const float dist = glm::distance(center, p);
            if (dist < nearest) {
                nearest = dist;
                q = p;
                deepest = &t;
            }
        }
        if (!deepest)
            break;
        glm::vec3 n;
        if (nearest > 1e-6f * radius) {
            n = (center - q) / nearest;
        } else {
            // On the surface: out of the side the sphere came from.
            const BvhTriangle& t = *deepest;
            n = glm::cross(t.v1 - t.v0, t.v2 - t.v0);
            const float len = glm::length(n);
            if (!(len > 0.0f))
                break;
            n /= len;
            if (glm::dot(n, motion) > 0.0f)
                n = -n;
        }
        center = q + n * radius * (1.0f + 1e-5f);
        touched = true;
    }
    return touched;
}

glm::vec3 SceneCollider::moveSphere(const glm::vec3& from, const glm::vec3& delta, float radius) const
{
    if (!(radius > 0.0f) || !std::isfinite(delta.x + delta.y + delta.z))
        return from + delta;
    const float length = glm::length(delta);
    const int steps = std::clamp(int(std::ceil(length / (0.5f * radius))), 1, 512);
    const glm::vec3 step = delta / float(steps);
    glm::vec3 center = from;
    for (int i = 0; i < steps; ++i) {
        center += step;
        resolve(center, radius, step);
    }
    return center;
}

} // namespace lucent
