#include "BenchRays.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace lucent {

std::vector<BvhRay> BenchRays::primary(const glm::vec3& lo, const glm::vec3& hi, int side)
{
    const glm::vec3 centre = 0.5f * (lo + hi);
    const float radius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
    const float halfFov = glm::radians(fovYDegrees) * 0.5f;
    const glm::vec3 back = glm::normalize(glm::vec3(viewFrom[0], viewFrom[1], viewFrom[2]));
    const glm::vec3 eye = centre + back * (radius / std::sin(halfFov));
    const glm::vec3 forward = -back;
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    const float extent = std::tan(halfFov);
    std::vector<BvhRay> rays;
    rays.reserve(std::size_t(side) * std::size_t(side));
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            const float sx = (2.0f * (float(x) + 0.5f) / float(side) - 1.0f) * extent;
            const float sy = (1.0f - 2.0f * (float(y) + 0.5f) / float(side)) * extent;
            rays.push_back(BvhRay{eye, glm::normalize(forward + sx * right + sy * up), 0.0f, INFINITY});
        }
    return rays;
}

std::vector<BvhRay> BenchRays::diffuse(const std::vector<BvhRay>& primary, const std::vector<BvhHit>& hits,
                                       std::span<const BvhTriangle> triangles, float offset, std::uint32_t seed)
{
    // mt19937's output sequence is fixed by the standard (the distributions are not): uniform
    // floats in [0, 1) from its top 24 bits.
    std::mt19937 rng(seed);
    auto uniform = [&] { return float(rng() >> 8) * 0x1p-24f; };
    std::vector<BvhRay> rays;
    rays.reserve(primary.size());
    for (std::size_t i = 0; i < primary.size(); ++i) {
        if (!hits[i].hit())
            continue;
        const BvhTriangle& tri = triangles[hits[i].triangle];
        glm::vec3 n = glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
        const float len = glm::length(n);
        const float r1 = uniform(), r2 = uniform(); // drawn for every hit: the set stays aligned
        if (!(len > 0.0f) || !std::isfinite(len))
            continue;
        n /= len;
        if (glm::dot(n, primary[i].direction) > 0.0f)
            n = -n;
        // Orthonormal basis about n (Duff et al. 2017).
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
        const glm::vec3 t1(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
        const glm::vec3 t2(b, sign + n.y * n.y * a, -n.y);
        const float phi = 2.0f * float(M_PI) * r1, r = std::sqrt(r2);
        const glm::vec3 dir = glm::normalize(r * std::cos(phi) * t1 + r * std::sin(phi) * t2 + std::sqrt(1.0f - r2) * n);
        const glm::vec3 p = primary[i].origin + hits[i].t * primary[i].direction;
        rays.push_back(BvhRay{p + offset * n, dir, 0.0f, INFINITY});
    }
    return rays;
}

std::string BenchRays::describe(int side, const char* offset, std::uint32_t seed)
{
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "primary: %dx%d pinhole, %.0f deg vertical fov, looking at the bounds' centre along -(%g, %g, %g), "
                  "Y up, bounding sphere framed; diffuse: one cosine-distributed ray per primary hit about the "
                  "geometric normal, origin offset %s along it, seed %u",
                  side, side, double(fovYDegrees), double(viewFrom[0]), double(viewFrom[1]), double(viewFrom[2]),
                  offset, seed);
    return buf;
}

} // namespace lucent
