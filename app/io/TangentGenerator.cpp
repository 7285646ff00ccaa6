#include "TangentGenerator.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace lucent {

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// Any unit vector perpendicular to n: the fallback where UVs give no direction.
glm::vec3 perpendicular(const glm::vec3& n)
{
    glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(glm::cross(n, a), n));
}

/// Appends to every vertex attribute a copy of vertex v; returns the new index. Skin and morph
/// attributes too: one left short would make the file invalid and skinning read past its end.
std::uint32_t duplicateVertex(Primitive& p, std::uint32_t v)
{
    auto copy = [v](auto& attr) {
        if (v < attr.size())
            attr.push_back(attr[v]);
    };
    copy(p.positions);
    copy(p.normals);
    copy(p.texcoords0);
    copy(p.texcoords1);
    copy(p.colors0);
    copy(p.joints0);
    copy(p.weights0);
    copy(p.joints1);
    copy(p.weights1);
    for (MorphTarget& t : p.targets) {
        copy(t.positions);
        copy(t.normals);
    }
    return std::uint32_t(p.positions.size() - 1);
}
} // namespace

bool TangentGenerator::generate(Primitive& p)
{
    const std::size_t n = p.positions.size();
    if (p.mode != PrimitiveMode::Triangles || p.normals.size() != n || p.texcoords0.size() != n || p.indices.size() < 3)
        return false;

    // Per corner: the face tangent projected into the vertex normal's plane, its angle weight
    // and handedness.
    struct Corner { glm::vec3 t{0.0f}; float weight = 0.0f; float sign = 1.0f; };
    std::vector<Corner> corners(p.indices.size());
    for (std::size_t f = 0; f + 2 < p.indices.size(); f += 3) {
        const std::uint32_t i[3] = {p.indices[f], p.indices[f + 1], p.indices[f + 2]};
        const glm::vec3 e1 = p.positions[i[1]] - p.positions[i[0]], e2 = p.positions[i[2]] - p.positions[i[0]];
        const glm::vec2 d1 = p.texcoords0[i[1]] - p.texcoords0[i[0]], d2 = p.texcoords0[i[2]] - p.texcoords0[i[0]];
        const float det = d1.x * d2.y - d2.x * d1.y;
        glm::vec3 faceT = det != 0.0f ? (e1 * d2.y - e2 * d1.y) / det : glm::vec3(0.0f);
        glm::vec3 faceB = det != 0.0f ? (e2 * d1.x - e1 * d2.x) / det : glm::vec3(0.0f);
        const glm::vec3 faceN = glm::cross(e1, e2);
        // glTF's bitangent, cross(N, T) * w, is the normal map's +Y: up in the image, the
        // direction of decreasing v (v = 0 is the top row). faceB runs along increasing v.
        const float sign = glm::dot(glm::cross(faceN, faceT), faceB) > 0.0f ? -1.0f : 1.0f;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 nrm = p.normals[i[k]];
            glm::vec3 t = faceT - nrm * glm::dot(nrm, faceT);
            const glm::vec3 a = p.positions[i[(k + 1) % 3]] - p.positions[i[k]];
            const glm::vec3 b = p.positions[i[(k + 2) % 3]] - p.positions[i[k]];
            const float la = glm::length(a), lb = glm::length(b), lt = glm::length(t);
            Corner& c = corners[f + std::size_t(k)];
            c.sign = sign;
            if (la > 0.0f && lb > 0.0f && lt > 0.0f && finite(t)) {
                c.t = t / lt;
                c.weight = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0f, 1.0f));
            }
        }
    }

    // Corners meet at a vertex per handedness; the second handedness gets its own vertex.
    std::map<std::pair<std::uint32_t, int>, std::uint32_t> target;
    for (std::size_t c = 0; c < p.indices.size(); ++c) {
        const std::uint32_t v = p.indices[c];
        const int side = corners[c].sign < 0.0f ? 1 : 0;
        auto it = target.find({v, side});
        if (it == target.end()) {
            const bool otherSideTaken = target.count({v, 1 - side}) != 0;
            it = target.emplace(std::make_pair(v, side), otherSideTaken ? duplicateVertex(p, v) : v).first;
        }
        p.indices[c] = it->second;
    }

    std::vector<glm::vec3> sum(p.positions.size(), glm::vec3(0.0f));
    std::vector<float> sign(p.positions.size(), 1.0f);
    for (std::size_t c = 0; c < p.indices.size(); ++c) {
        sum[p.indices[c]] += corners[c].t * corners[c].weight;
        sign[p.indices[c]] = corners[c].sign;
    }
    p.tangents.resize(p.positions.size());
    for (std::size_t v = 0; v < p.positions.size(); ++v) {
        const glm::vec3 nrm = p.normals[v];
        glm::vec3 t = sum[v] - nrm * glm::dot(nrm, sum[v]);
        float l = glm::length(t);
        t = l > 1e-12f && finite(t) ? t / l : (finite(nrm) && glm::length(nrm) > 0.0f ? perpendicular(glm::normalize(nrm)) : glm::vec3(1, 0, 0));
        p.tangents[v] = glm::vec4(t, sign[v]);
    }
    return true;
}

} // namespace lucent
