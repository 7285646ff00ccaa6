// Two-level traversal in GLSL over the layout GpuSceneBvh uploads (renderer/pathtrace): the TLAS
// over instances and every BLAS concatenated into one node, one reference and one triangle array
// (the TLAS first, at offset 0), with per-entry offsets. Rays enter an instance through its
// inverse matrix, not renormalised, so t is world-space in every BLAS as in SceneBvh::traverse;
// box and triangle tests are bvh_traversal.glsl's, so hits match the CPU's.
//
// The including shader declares, before including this file, the three arrays of
// bvh_traversal.glsl (bvhNodes, bvhTriangleRefs, bvhTriangles) and
//   buffer SceneEntries { SceneEntry sceneEntries[]; };
// where the TLAS leaves' references index sceneEntries.
//
// With SCENE_TRAVERSAL_COUNT defined, every sceneTrace adds the nodes it enters (TLAS and BLAS,
// the root included when the ray enters its box) and the triangles it tests to the two globals
// below, as SceneBvh's counting traversal does on the CPU; the caller zeroes them before the
// query it measures. Without the define the counters do not exist.
#ifndef LUCENT_SCENE_TRAVERSAL_GLSL
#define LUCENT_SCENE_TRAVERSAL_GLSL

#include "bvh_traversal.glsl"

#ifdef SCENE_TRAVERSAL_COUNT
uint sceneNodesEntered = 0u;
uint sceneTrianglesTested = 0u;
#define SCENE_COUNT_NODE() ++sceneNodesEntered
#define SCENE_COUNT_TRIANGLES(n) sceneTrianglesTested += (n)
#else
#define SCENE_COUNT_NODE()
#define SCENE_COUNT_TRIANGLES(n)
#endif

struct SceneHitInfo
{
    float t, u, v;
    uint triangle; // within the mesh's BLAS triangles; BVH_NO_HIT when nothing was hit
    uint entry;    // index into sceneEntries
};

// One BLAS from node `nodeBase` on: the nearest hit closer than `best` (updated), or any hit.
bool sceneTraceBlas(SceneEntry e, vec3 origin, vec3 direction, float tMin, inout float best, bool anyHit,
                    inout SceneHitInfo hit, uint entry)
{
    const float inf = uintBitsToFloat(0x7f800000u);
    uint nodeBase = e.offsets.x, refBase = e.offsets.y, triBase = e.offsets.z;
    vec3 invDir = 1.0 / direction;
    if (bvhEnterBox(nodeBase, origin, invDir, tMin, best) == inf)
        return false;
    WatertightRay wr = makeWatertightRay(origin, direction);
    uint stackNode[BVH_MAX_DEPTH];
    float stackT[BVH_MAX_DEPTH];
    int top = 0;
    uint index = nodeBase;
    bool found = false;
    for (;;) {
        uint count = bvhNodes[index].triangleCount;
        uint first = bvhNodes[index].firstChildOrTriangle;
        bool descend = false;
        SCENE_COUNT_NODE();
        if (count > 0u) {
            SCENE_COUNT_TRIANGLES(count);
            for (uint i = refBase + first; i < refBase + first + count; ++i) {
                uint id = bvhTriangleRefs[i];
                float t, u, v;
                if (intersectWatertight(wr, triBase + id, tMin, best, t, u, v)) {
                    best = t;
                    hit.t = t;
                    hit.u = u;
                    hit.v = v;
                    hit.triangle = id;
                    hit.entry = entry;
                    found = true;
                    if (anyHit)
                        return true;
                }
            }
        } else {
            uint c = nodeBase + first;
            float d0 = bvhEnterBox(c, origin, invDir, tMin, best);
            float d1 = bvhEnterBox(c + 1u, origin, invDir, tMin, best);
            uint nearNode = c, farNode = c + 1u;
            if (d1 < d0) {
                float s = d0; d0 = d1; d1 = s;
                nearNode = c + 1u;
                farNode = c;
            }
            if (d0 != inf) {
                if (d1 != inf && top < BVH_MAX_DEPTH) {
                    stackNode[top] = farNode;
                    stackT[top] = d1;
                    ++top;
                }
                index = nearNode;
                descend = true;
            }
        }
        if (descend)
            continue;
        bool popped = false;
        while (top > 0) {
            --top;
            if (anyHit || stackT[top] <= best * BVH_FAR_SCALE) {
                index = stackNode[top];
                popped = true;
                break;
            }
        }
        if (!popped)
            return found;
    }
}

// The nearest hit over all instances in (tMin, tMax), or with anyHit the first one found.
SceneHitInfo sceneTrace(vec3 origin, vec3 direction, float tMin, float tMax, bool anyHit)
{
    SceneHitInfo hit;
    hit.t = tMax;
    hit.u = hit.v = 0.0;
    hit.triangle = BVH_NO_HIT;
    hit.entry = BVH_NO_HIT;
    const float inf = uintBitsToFloat(0x7f800000u);
    if (!bvhFinite(origin) || !bvhFinite(direction) || isnan(tMin))
        return hit;
    if (bvhNodes[0].triangleCount == 0u && bvhNodes[0].firstChildOrTriangle == 0u)
        return hit; // no instance
    vec3 invDir = 1.0 / direction;
    float best = tMax;
    if (bvhEnterBox(0u, origin, invDir, tMin, best) == inf)
        return hit;
    uint stackNode[BVH_MAX_DEPTH];
    float stackT[BVH_MAX_DEPTH];
    int top = 0;
    uint index = 0u;
    for (;;) {
        uint count = bvhNodes[index].triangleCount;
        uint first = bvhNodes[index].firstChildOrTriangle;
        bool descend = false;
        SCENE_COUNT_NODE();
        if (count > 0u) {
            for (uint i = first; i < first + count; ++i) {
                uint entry = bvhTriangleRefs[i];
                SceneEntry e = sceneEntries[entry];
                // precise and in glm's order (mat4 * vec4 sums pairs, mat3 * vec3 runs left to
                // right): the instance-space ray rounds as SceneBvh's does, or grazing hits move.
                precise vec3 o = (e.toObject[0].xyz * origin.x + e.toObject[1].xyz * origin.y) +
                                 (e.toObject[2].xyz * origin.z + e.toObject[3].xyz);
                precise vec3 d = e.toObject[0].xyz * direction.x + e.toObject[1].xyz * direction.y +
                                 e.toObject[2].xyz * direction.z;
                if (sceneTraceBlas(e, o, d, tMin, best, anyHit, hit, entry) && anyHit)
                    return hit;
            }
        } else {
            float d0 = bvhEnterBox(first, origin, invDir, tMin, best);
            float d1 = bvhEnterBox(first + 1u, origin, invDir, tMin, best);
            uint nearNode = first, farNode = first + 1u;
            if (d1 < d0) {
                float s = d0; d0 = d1; d1 = s;
                nearNode = first + 1u;
                farNode = first;
            }
            if (d0 != inf) {
                if (d1 != inf && top < BVH_MAX_DEPTH) {
                    stackNode[top] = farNode;
                    stackT[top] = d1;
                    ++top;
                }
                index = nearNode;
                descend = true;
            }
        }
        if (descend)
            continue;
        bool popped = false;
        while (top > 0) {
            --top;
            if (anyHit || stackT[top] <= best * BVH_FAR_SCALE) {
                index = stackNode[top];
                popped = true;
                break;
            }
        }
        if (!popped)
            return hit;
    }
}

#endif
