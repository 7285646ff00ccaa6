#include "SceneBvhTestScenes.h"

#include "BvhTestMeshes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <random>

namespace lucent::scenebvhtest {

using namespace lucent::bvhtest;

std::uint32_t addMesh(RenderScene& scene, std::span<const BvhTriangle> triangles, int primitives)
{
    RenderMesh mesh;
    mesh.firstPrimitive = std::uint32_t(scene.primitives.size());
    const std::size_t per = (triangles.size() + std::size_t(primitives) - 1) / std::size_t(primitives);
    for (std::size_t begin = 0; begin < triangles.size(); begin += per) {
        const std::size_t end = std::min(triangles.size(), begin + per);
        RenderPrimitive prim;
        // A gap of unused vertices first, so a wrong base vertex shows.
        scene.vertices.resize(scene.vertices.size() + 5);
        prim.baseVertex = std::int32_t(scene.vertices.size());
        prim.firstIndex = std::uint32_t(scene.indices.size());
        prim.material = std::int32_t(scene.primitives.size() - mesh.firstPrimitive);
        prim.boundsMin = glm::vec3(INFINITY);
        prim.boundsMax = glm::vec3(-INFINITY);
        for (std::size_t t = begin; t < end; ++t)
            for (glm::vec3 p : {triangles[t].v0, triangles[t].v1, triangles[t].v2}) {
                RenderVertex v{};
                v.position = p;
                scene.indices.push_back(std::uint32_t(scene.vertices.size()) - std::uint32_t(prim.baseVertex));
                scene.vertices.push_back(v);
                prim.boundsMin = glm::min(prim.boundsMin, p);
                prim.boundsMax = glm::max(prim.boundsMax, p);
            }
        prim.indexCount = std::uint32_t(scene.indices.size()) - prim.firstIndex;
        scene.primitives.push_back(prim);
    }
    mesh.primitiveCount = std::uint32_t(scene.primitives.size()) - mesh.firstPrimitive;
    scene.meshes.push_back(mesh);
    return std::uint32_t(scene.meshes.size() - 1);
}

RenderScene syntheticScene(std::uint32_t seed)
{
    RenderScene scene;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const std::uint32_t sphere = addMesh(scene, closedSphere(2, glm::vec3(0.0f), 1.0f), 3);
    const std::uint32_t soup = addMesh(scene, triangleSoup(300, glm::vec3(-1.0f), 2.0f, seed + 1), 2);
    const std::uint32_t plane = addMesh(scene, planeGrid(8, glm::vec3(-20.0f, -20.0f, 0.0f), 40.0f), 1);
    addMesh(scene, triangleSoup(50, glm::vec3(0.0f), 1.0f, seed + 2), 1); // no instance uses it
    const std::uint32_t copy = addMesh(scene, closedSphere(2, glm::vec3(0.0f), 1.0f), 3);
    scene.nodeMeshes[99] = copy;

    auto rotation = [&] {
        glm::vec3 axis = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) - 0.5f + glm::vec3(1e-3f));
        return glm::rotate(glm::mat4(1.0f), 6.2831853f * unit(rng), axis);
    };
    std::uint64_t node = 1;
    // A lattice of spheres and soups that overlap their neighbours a little.
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
            for (int k = 0; k < 2; ++k) {
                glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(i * 2.5f - 6.0f, j * 2.5f - 6.0f, k * 3.0f + 1.0f));
                m = m * rotation();
                const float s = 0.6f + unit(rng);
                m = glm::scale(m, glm::vec3(s, s * (0.5f + unit(rng)), s));
                if ((i + j + k) % 7 == 0)
                    m = glm::scale(m, glm::vec3(-1.0f, 1.0f, 1.0f)); // mirrored
                scene.instances.push_back({m, (i + j + k) % 3 == 0 ? soup : sphere, node++});
            }
    scene.instances.push_back({glm::rotate(glm::mat4(1.0f), 0.1f, glm::vec3(1, 0, 0)), plane, node++});
    // Flattened to nothing: cannot be hit.
    scene.instances.push_back({glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f)), sphere, node++});
    // The deformed copy of node 99 is in world space already.
    scene.instances.push_back({glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 6.0f)), copy, 99});
    return scene;
}

void deformMesh(RenderScene& scene, std::uint32_t mesh, float amount, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> offset(-amount, amount);
    const RenderMesh& m = scene.meshes[mesh];
    for (std::uint32_t p = m.firstPrimitive; p < m.firstPrimitive + m.primitiveCount; ++p) {
        const RenderPrimitive& prim = scene.primitives[p];
        for (std::uint32_t i = 0; i < prim.indexCount; ++i)
            scene.vertices[std::size_t(prim.baseVertex + std::int32_t(scene.indices[prim.firstIndex + i]))].position +=
                glm::vec3(offset(rng), offset(rng), offset(rng));
    }
}

std::vector<BvhTriangle> worldTriangles(const RenderScene& scene, std::vector<glm::uvec2>* owner)
{
    std::vector<BvhTriangle> out;
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
        const RenderInstance& inst = scene.instances[i];
        if (glm::determinant(glm::dmat4(inst.world)) == 0.0)
            continue; // SceneBvh leaves singular instances out (see SceneBvh.h)
        const RenderMesh& m = scene.meshes[inst.mesh];
        std::uint32_t meshTriangle = 0;
        for (std::uint32_t p = m.firstPrimitive; p < m.firstPrimitive + m.primitiveCount; ++p) {
            const RenderPrimitive& prim = scene.primitives[p];
            auto at = [&](std::uint32_t k) {
                const RenderVertex& v = scene.vertices[std::size_t(prim.baseVertex + std::int32_t(scene.indices[prim.firstIndex + k]))];
                return glm::vec3(inst.world * glm::vec4(v.position, 1.0f));
            };
            for (std::uint32_t k = 0; k + 2 < prim.indexCount; k += 3) {
                out.push_back({at(k), at(k + 1), at(k + 2)});
                if (owner)
                    owner->push_back({i, meshTriangle});
                ++meshTriangle;
            }
        }
    }
    return out;
}

std::vector<BvhRay> sceneRays(const RenderScene& scene, std::size_t count, std::uint32_t seed)
{
    return randomRays(worldTriangles(scene), count, seed);
}

std::vector<glm::mat4> instanceInverses(const RenderScene& scene)
{
    std::vector<glm::mat4> out;
    for (const RenderInstance& inst : scene.instances) {
        const glm::dmat4 world(inst.world);
        const double det = glm::determinant(world);
        out.push_back(std::isfinite(det) && det != 0.0 ? glm::mat4(glm::inverse(world)) : glm::mat4(NAN));
    }
    return out;
}

SceneBvhHit bruteForceInstances(const SceneBvh& bvh, const RenderScene& scene, std::span<const glm::mat4> inverses,
                                const BvhRay& ray)
{
    SceneBvhHit best;
    BvhHit running;
    running.t = ray.tMax;
    for (std::uint32_t i = 0; i < scene.instances.size(); ++i) {
        const RenderInstance& inst = scene.instances[i];
        const glm::mat4& toObject = inverses[i];
        if (std::isnan(toObject[0][0]))
            continue;
        const SceneBlas& blas = bvh.blases()[inst.mesh];
        BvhRay local{glm::vec3(toObject * glm::vec4(ray.origin, 1.0f)), glm::mat3(toObject) * ray.direction,
                     ray.tMin, ray.tMax};
        if (intersectBruteForce(blas.triangles, local, running)) {
            best.t = running.t;
            best.u = running.u;
            best.v = running.v;
            best.instance = i;
            best.mesh = inst.mesh;
            best.meshTriangle = running.triangle;
        }
    }
    return best;
}

} // namespace lucent::scenebvhtest
