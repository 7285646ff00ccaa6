#pragma once
// Sphere collision against a scene's BVHs for the fly camera: which triangles a box touches, and
// where a sphere moved by some displacement ends when it may not pass through the scene. It slides
// along what it touches, as IDKEngine's camera does along walls.

#include "SceneBvh.h"
#include "scene/RenderScene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>

namespace lucent {

class SceneCollider
{
public:
    /// Both must outlive the collider and match (the BVH built or updated from that scene).
    SceneCollider(const SceneBvh& bvh, const RenderScene& scene) : bvh_(bvh), scene_(scene) {}

    /// Calls `visit` with every world-space triangle whose box overlaps [lo, hi] (a superset of
    /// the triangles that do: boxes are tested, not the triangles themselves).
    void overlapBox(const glm::vec3& lo, const glm::vec3& hi,
                    const std::function<void(const BvhTriangle& world)>& visit) const;

    /// Moves a sphere of `radius` from `from` by `delta`: in steps of at most half the radius (so
    /// it cannot tunnel through thin walls), each followed by pushing it out of every triangle it
    /// overlaps. The motion into a surface is removed and the motion along it kept: sliding.
    /// A sphere that starts inside geometry is pushed out the way it moves.
    glm::vec3 moveSphere(const glm::vec3& from, const glm::vec3& delta, float radius) const;

    /// Whether a sphere at `center` overlaps any triangle.
    bool overlapsSphere(const glm::vec3& center, float radius) const;

private:
    /// Pushes the sphere out of the triangles it overlaps; `motion` orients the push for a
    /// centre lying exactly on a triangle. Returns whether it touched anything.
    bool resolve(glm::vec3& center, float radius, const glm::vec3& motion) const;

    const SceneBvh& bvh_;
    const RenderScene& scene_;
};

/// The point of a triangle nearest to `p` (Voronoi regions of vertices, edges and face).
glm::vec3 closestPointOnTriangle(const glm::vec3& p, const BvhTriangle& t);

} // namespace lucent
