#include "GltfConformance.h"

#include "TangentGenerator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lucent {

namespace {

// The validator accepts a unit vector within 0.00674 of length one; repairing at a tighter bound
// keeps a margin, and a normalized float lands within 1e-7, so a second pass leaves it alone.
constexpr double kUnitTolerance = 0.005;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool unit(const glm::vec3& v)
{
    const double len = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
    return std::abs(len - 1.0) <= kUnitTolerance; // false for NaN
}

/// v scaled to unit length; `fallback` where v has no direction (zero, NaN, infinite).
glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback)
{
    const float len = glm::length(v);
    return finite(v) && len > 0.0f && std::isfinite(len) ? v / len : fallback;
}

glm::vec3 perpendicular(const glm::vec3& n)
{
    const glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(glm::cross(n, a), n));
}

bool materialNeedsTangents(const Material* m)
{
    return m && (m->normalTexture.valid() || (m->clearcoat && m->clearcoat->normalTexture.valid()));
}

/// The skin influences of one vertex as the validator sums them: component by component, sets
/// interleaved, in float. `threshold` grows by 2e-7 per weight summed, as the validator's does.
struct WeightSum
{
    float sum = 0.0f;
    double threshold = 0.0;
    bool conforms() const { return std::abs(double(sum) - 1.0) <= threshold; }
};

WeightSum weightSum(const glm::vec4* sets[2], int setCount)
{
    WeightSum s;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < setCount; ++k)
            if ((*sets[k])[c] > 0.0f) {
                s.sum += (*sets[k])[c];
                s.threshold += 2e-7;
            }
    return s;
}

int weightSetCount(const Primitive& p)
{
    const std::size_t n = p.positions.size();
    if (p.weights0.size() != n || p.joints0.size() != n)
        return 0;
    return p.weights1.size() == n && p.joints1.size() == n ? 2 : 1;
}

bool weightsConform(const Primitive& p)
{
    const int sets = weightSetCount(p);
    for (std::size_t v = 0; sets > 0 && v < p.positions.size(); ++v) {
        const glm::vec4* w[2] = {&p.weights0[v], sets > 1 ? &p.weights1[v] : nullptr};
        const glm::uvec4* j[2] = {&p.joints0[v], sets > 1 ? &p.joints1[v] : nullptr};
        if (!weightSum(w, sets).conforms())
            return false;
        for (int k = 0; k < sets; ++k)
            for (int c = 0; c < 4; ++c)
                if ((*w[k])[c] < 0.0f || ((*w[k])[c] == 0.0f && (*j[k])[c] != 0))
                    return false;
    }
    return true;
}

void repairWeights(Primitive& p)
{
    const int sets = weightSetCount(p);
    for (std::size_t v = 0; sets > 0 && v < p.positions.size(); ++v) {
        glm::vec4* w[2] = {&p.weights0[v], sets > 1 ? &p.weights1[v] : nullptr};
        glm::uvec4* j[2] = {&p.joints0[v], sets > 1 ? &p.joints1[v] : nullptr};
        double total = 0.0;
        for (int k = 0; k < sets; ++k)
            for (int c = 0; c < 4; ++c) {
                float& x = (*w[k])[c];
                x = std::isfinite(x) && x > 0.0f ? x : 0.0f;
                total += x;
            }
        const glm::vec4* ro[2] = {w[0], w[1]};
        if (!weightSum(ro, sets).conforms()) {
            if (total > 0.0) {
                for (int k = 0; k < sets; ++k)
                    *w[k] = glm::vec4(glm::dvec4(*w[k]) / total);
            } else {
                *w[0] = glm::vec4(1, 0, 0, 0); // no influence at all: follow the first joint
            }
            // Float rounding can leave the sum a few steps off: the largest weight takes the rest.
            for (int pass = 0; pass < 4 && !weightSum(ro, sets).conforms(); ++pass) {
                float* largest = &(*w[0])[0];
                for (int k = 0; k < sets; ++k)
                    for (int c = 0; c < 4; ++c)
                        if ((*w[k])[c] > *largest)
                            largest = &(*w[k])[c];
                *largest += 1.0f - weightSum(ro, sets).sum;
            }
        }
        for (int k = 0; k < sets; ++k)
            for (int c = 0; c < 4; ++c)
                if ((*w[k])[c] == 0.0f)
                    (*j[k])[c] = 0;
    }
}

bool normalsConform(const Primitive& p)
{
    return std::all_of(p.normals.begin(), p.normals.end(), unit);
}

bool tangentsConform(const Primitive& p)
{
    return std::all_of(p.tangents.begin(), p.tangents.end(),
                       [](const glm::vec4& t) { return unit(glm::vec3(t)) && (t.w == 1.0f || t.w == -1.0f); });
}

/// A normal without direction takes the face normal of a triangle it belongs to, else +Z.
void repairNormals(Primitive& p)
{
    std::vector<bool> broken(p.normals.size());
    for (std::size_t v = 0; v < p.normals.size(); ++v) {
        broken[v] = !unit(p.normals[v]);
        if (broken[v])
            p.normals[v] = unitOr(p.normals[v], glm::vec3(0.0f));
    }
    if (p.mode == PrimitiveMode::Triangles && p.normals.size() == p.positions.size()) {
        auto vertex = [&](std::size_t c) { return p.indices.empty() ? std::uint32_t(c) : p.indices[c]; };
        const std::size_t corners = p.indices.empty() ? p.positions.size() : p.indices.size();
        for (std::size_t f = 0; f + 2 < corners; f += 3) {
            const std::uint32_t i[3] = {vertex(f), vertex(f + 1), vertex(f + 2)};
            if (i[0] >= p.positions.size() || i[1] >= p.positions.size() || i[2] >= p.positions.size())
                continue;
            const glm::vec3 face = unitOr(glm::cross(p.positions[i[1]] - p.positions[i[0]], p.positions[i[2]] - p.positions[i[0]]),
                                          glm::vec3(0.0f));
            for (std::uint32_t v : i)
                if (broken[v] && p.normals[v] == glm::vec3(0.0f))
                    p.normals[v] = face;
        }
    }
    for (std::size_t v = 0; v < p.normals.size(); ++v)
        if (broken[v] && p.normals[v] == glm::vec3(0.0f))
            p.normals[v] = glm::vec3(0, 0, 1);
}

void repairTangents(Primitive& p)
{
    for (std::size_t v = 0; v < p.tangents.size(); ++v) {
        glm::vec4& t = p.tangents[v];
        if (!unit(glm::vec3(t))) {
            const glm::vec3 n = v < p.normals.size() ? p.normals[v] : glm::vec3(0, 0, 1);
            t = glm::vec4(unitOr(glm::vec3(t), perpendicular(n)), t.w);
        }
        if (t.w != 1.0f && t.w != -1.0f)
            t.w = t.w < 0.0f ? -1.0f : 1.0f;
    }
}

bool wantsTangents(const Primitive& p, const Material* material)
{
    return p.tangents.empty() && materialNeedsTangents(material) && p.mode == PrimitiveMode::Triangles &&
           p.normals.size() == p.positions.size() && p.texcoords0.size() == p.positions.size() && p.indices.size() >= 3;
}

bool increasing(const std::vector<float>& t)
{
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]))
            return false;
    return true;
}

} // namespace

std::optional<Primitive> GltfConformance::repaired(const Primitive& p, const Material* material)
{
    const bool normals = normalsConform(p), tangents = tangentsConform(p), weights = weightsConform(p);
    const bool generate = wantsTangents(p, material);
    if (normals && tangents && weights && !generate)
        return std::nullopt;
    Primitive out = p;
    if (!normals)
        repairNormals(out);
    // A clearcoat normal map without a base normal map gives a viewer nothing to derive tangents
    // from: the file has to carry them.
    if (generate)
        TangentGenerator::generate(out);
    if (!tangentsConform(out))
        repairTangents(out);
    if (!weights)
        repairWeights(out);
    return out;
}

std::vector<float> GltfConformance::increasingTimes(const std::vector<float>& times)
{
    std::vector<float> t = times;
    for (std::size_t i = 1; i < t.size(); ++i)
        if (!(t[i] > t[i - 1]) && std::isfinite(t[i - 1]))
            t[i] = std::nextafter(t[i - 1], std::numeric_limits<float>::infinity());
    return t;
}

void GltfConformance::repair(Scene& scene)
{
    for (Mesh& mesh : scene.meshes)
        for (Primitive& p : mesh.primitives) {
            const Material* m = p.material >= 0 && p.material < int(scene.materials.size()) ? &scene.materials[p.material] : nullptr;
            if (std::optional<Primitive> fixed = repaired(p, m))
                p = std::move(*fixed);
        }
    for (Animation& a : scene.animations)
        for (AnimationSampler& s : a.samplers)
            if (!increasing(s.times))
                s.times = increasingTimes(s.times);
}

} // namespace lucent
