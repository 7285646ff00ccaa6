#include "BvhTestMeshes.h"

#include "document/RenderSceneBuilder.h"
#include "io/GltfImporter.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <thread>

namespace lucent::bvhtest {

std::vector<BvhTriangle> loadSceneTriangles(const std::string& path)
{
    ImportResult r = GltfImporter::load(path, ImageDecoding::Deferred);
    if (!r.ok)
        return {};
    RenderScene rs = RenderSceneBuilder::build(r.scene);
    std::vector<BvhTriangle> out;
    out.reserve(rs.triangleCount());
    for (const RenderInstance& inst : rs.instances) {
        const RenderMesh& m = rs.meshes[inst.mesh];
        for (std::uint32_t p = m.firstPrimitive; p < m.firstPrimitive + m.primitiveCount; ++p) {
            const RenderPrimitive& prim = rs.primitives[p];
            auto at = [&](std::uint32_t i) {
                const RenderVertex& v = rs.vertices[prim.baseVertex + rs.indices[prim.firstIndex + i]];
                return glm::vec3(inst.world * glm::vec4(v.position, 1.0f));
            };
            for (std::uint32_t i = 0; i + 2 < prim.indexCount; i += 3)
                out.push_back({at(i), at(i + 1), at(i + 2)});
        }
    }
    return out;
}

std::vector<BvhTriangle> closedSphere(int subdivisions, glm::vec3 centre, float radius)
{
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
    std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<glm::uvec3> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto middle = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto [it, added] = mid.try_emplace({key.first, key.second}, std::uint32_t(v.size()));
            if (added)
                v.push_back((v[a] + v[b]) * 0.5f);
            return it->second;
        };
        std::vector<glm::uvec3> next;
        for (glm::uvec3 tri : f) {
            std::uint32_t a = middle(tri.x, tri.y), b = middle(tri.y, tri.z), c = middle(tri.z, tri.x);
            next.insert(next.end(), {{tri.x, a, c}, {tri.y, b, a}, {tri.z, c, b}, {a, b, c}});
        }
        f = std::move(next);
    }
    for (glm::vec3& p : v)
        p = centre + glm::normalize(p) * radius;
    std::vector<BvhTriangle> out;
    for (glm::uvec3 tri : f)
        out.push_back({v[tri.x], v[tri.y], v[tri.z]});
    return out;
}

std::vector<BvhTriangle> planeGrid(int cells, glm::vec3 origin, float size)
{
    std::vector<BvhTriangle> out;
    const float step = size / float(cells);
    auto at = [&](int i, int j) { return origin + glm::vec3(float(i) * step, float(j) * step, 0.0f); };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            out.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            out.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return out;
}

std::vector<BvhTriangle> triangleSoup(int count, glm::vec3 origin, float extent, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(0.0f, extent), offset(-0.05f * extent, 0.05f * extent);
    std::vector<BvhTriangle> out;
    for (int i = 0; i < count; ++i) {
        glm::vec3 c(pos(rng), pos(rng), pos(rng));
        glm::vec3 a = c + glm::vec3(offset(rng), offset(rng), offset(rng));
        glm::vec3 b = c + glm::vec3(offset(rng), offset(rng), offset(rng));
        glm::vec3 d = c + glm::vec3(offset(rng), offset(rng), offset(rng));
        out.push_back({origin + a, origin + b, origin + d});
    }
    return out;
}

std::vector<BvhTriangle> slivers(int count, std::uint32_t seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-50.0f, 50.0f), unit(-1.0f, 1.0f);
    std::vector<BvhTriangle> out;
    for (int i = 0; i < count; ++i) {
        glm::vec3 a(pos(rng), pos(rng), pos(rng));
        glm::vec3 dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + glm::vec3(1e-3f));
        glm::vec3 side = glm::normalize(glm::cross(dir, glm::vec3(0.3f, 0.5f, 0.8f)));
        glm::vec3 b = a + dir * 40.0f;
        glm::vec3 c = a + dir * 20.0f + side * 4e-4f;
        out.push_back({a, b, c});
    }
    return out;
}

std::vector<BvhTriangle> withDegenerates(int count, std::uint32_t seed)
{
    std::vector<BvhTriangle> out = triangleSoup(count, glm::vec3(0.0f), 10.0f, seed);
    for (std::size_t i = 0; i < out.size(); i += 2) {
        BvhTriangle& t = out[i];
        switch ((i / 2) % 3) {
        case 0: t.v2 = t.v1; break;                         // repeated vertex
        case 1: t.v2 = t.v0 + (t.v1 - t.v0) * 0.25f; break; // collinear
        default: t.v1 = t.v2 = t.v0; break;                 // a point
        }
    }
    return out;
}

std::vector<BvhRay> randomRays(std::span<const BvhTriangle> triangles, std::size_t count, std::uint32_t seed)
{
    std::vector<std::uint32_t> finite;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const BvhTriangle& t = triangles[i];
        bool ok = true;
        for (glm::vec3 p : {t.v0, t.v1, t.v2})
            ok = ok && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        if (!ok)
            continue;
        finite.push_back(std::uint32_t(i));
        lo = glm::min(lo, glm::min(t.v0, glm::min(t.v1, t.v2)));
        hi = glm::max(hi, glm::max(t.v0, glm::max(t.v1, t.v2)));
    }
    if (finite.empty()) {
        lo = glm::vec3(-1.0f);
        hi = glm::vec3(1.0f);
    }
    const glm::vec3 margin = (hi - lo) * 0.1f + glm::vec3(1e-3f);
    lo -= margin;
    hi += margin;

    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto inBox = [&] { return lo + (hi - lo) * glm::vec3(unit(rng), unit(rng), unit(rng)); };
    auto direction = [&] {
        float z = 2.0f * unit(rng) - 1.0f, phi = glm::two_pi<float>() * unit(rng);
        float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        return glm::vec3(r * std::cos(phi), r * std::sin(phi), z);
    };
    std::vector<BvhRay> rays(count);
    for (std::size_t i = 0; i < count; ++i) {
        BvhRay& ray = rays[i];
        ray.origin = inBox();
        if (i % 2 == 1 && !finite.empty()) {
            const BvhTriangle& t = triangles[finite[rng() % finite.size()]];
            float a = unit(rng), b = unit(rng);
            if (a + b > 1.0f) {
                a = 1.0f - a;
                b = 1.0f - b;
            }
            ray.direction = t.v0 + (t.v1 - t.v0) * a + (t.v2 - t.v0) * b - ray.origin; // hit near t = 1
        } else {
            ray.direction = direction();
        }
        switch (i % 8) {
        case 3: ray.tMax = 0.5f + unit(rng); break;
        case 5: ray.tMin = 0.25f * unit(rng); break;
        default: break;
        }
    }
    return rays;
}

std::vector<BvhHit> bruteForceHits(std::span<const BvhTriangle> triangles, std::span<const BvhRay> rays)
{
    std::vector<BvhHit> hits(rays.size());
    const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w)
        pool.emplace_back([&, w] {
            for (std::size_t i = w; i < rays.size(); i += workers)
                intersectBruteForce(triangles, rays[i], hits[i]);
        });
    for (std::thread& t : pool)
        t.join();
    return hits;
}

} // namespace lucent::bvhtest
