#include "MeshShapes.h"

#include <cmath>

namespace lucent::shapes {

namespace {
void addQuad(Primitive& p, glm::vec3 origin, glm::vec3 u, glm::vec3 v, glm::vec2 uvScale)
{
    auto base = std::uint32_t(p.positions.size());
    glm::vec3 n = glm::normalize(glm::cross(u, v));
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2& c : corners) {
        p.positions.push_back(origin + u * c.x + v * c.y);
        p.normals.push_back(n);
        p.texcoords0.push_back(glm::vec2(c.x, 1.0f - c.y) * uvScale);
        p.tangents.push_back(glm::vec4(glm::normalize(u), 1.0f));
    }
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}
} // namespace

Primitive box(glm::vec3 size)
{
    Primitive p;
    glm::vec3 h = size * 0.5f;
    // Each face: origin corner, then two edges whose cross product points outwards.
    addQuad(p, {-h.x, -h.y, h.z}, {size.x, 0, 0}, {0, size.y, 0}, {1, 1});   // +Z
    addQuad(p, {h.x, -h.y, -h.z}, {-size.x, 0, 0}, {0, size.y, 0}, {1, 1});  // -Z
    addQuad(p, {h.x, -h.y, h.z}, {0, 0, -size.z}, {0, size.y, 0}, {1, 1});   // +X
    addQuad(p, {-h.x, -h.y, -h.z}, {0, 0, size.z}, {0, size.y, 0}, {1, 1});  // -X
    addQuad(p, {-h.x, h.y, h.z}, {size.x, 0, 0}, {0, 0, -size.z}, {1, 1});   // +Y
    addQuad(p, {-h.x, -h.y, -h.z}, {size.x, 0, 0}, {0, 0, size.z}, {1, 1});  // -Y
    return p;
}

Primitive sphere(float radius, int segments, int rings)
{
    Primitive p;
    const float pi = 3.14159265358979f;
    for (int r = 0; r <= rings; ++r) {
        float v = float(r) / float(rings);
        float theta = v * pi;
        for (int s = 0; s <= segments; ++s) {
            float u = float(s) / float(segments);
            float phi = u * 2.0f * pi;
            glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            p.positions.push_back(n * radius);
            p.normals.push_back(n);
            p.texcoords0.push_back({u, v});
            p.tangents.push_back(glm::vec4(-std::sin(phi), 0.0f, -std::cos(phi), 1.0f));
        }
    }
    const auto row = std::uint32_t(segments + 1);
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            std::uint32_t a = std::uint32_t(r) * row + std::uint32_t(s), b = a + row;
            if (r != 0)
                p.indices.insert(p.indices.end(), {a, b, a + 1});
            if (r != rings - 1)
                p.indices.insert(p.indices.end(), {a + 1, b, b + 1});
        }
    return p;
}

Primitive plane(glm::vec2 size, float uvRepeat)
{
    Primitive p;
    addQuad(p, {-size.x * 0.5f, 0.0f, size.y * 0.5f}, {size.x, 0, 0}, {0, 0, -size.y}, glm::vec2(uvRepeat));
    return p;
}

} // namespace lucent::shapes
