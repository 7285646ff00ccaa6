#include "BenchScene.h"

#include "document/DefaultScene.h"
#include "document/RenderSceneBuilder.h"
#include "io/SceneImporter.h"

#include <glm/gtc/matrix_transform.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>

namespace lucent {

namespace {

/// Splits "PATH@rotYDEG" into PATH and DEG (0 without a suffix); false for a malformed suffix.
bool parseSpec(const std::string& spec, std::string* path, float* degrees)
{
    *path = spec;
    *degrees = 0.0f;
    const std::size_t at = spec.rfind("@rotY");
    if (at == std::string::npos)
        return true;
    const char* begin = spec.data() + at + 5;
    const char* end = spec.data() + spec.size();
    auto [stop, ec] = std::from_chars(begin, end, *degrees);
    if (ec != std::errc() || stop != end || !std::isfinite(*degrees))
        return false;
    *path = spec.substr(0, at);
    return true;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

bool BenchScene::load(const std::string& spec, BenchScene* out, std::string* error)
{
    std::string path;
    float degrees = 0.0f;
    if (!parseSpec(spec, &path, &degrees)) {
        *error = "malformed scene spec '" + spec + "' (expected PATH or PATH@rotYDEGREES)";
        return false;
    }
    Scene scene;
    if (path == ":default") {
        scene = makeDefaultScene();
    } else {
        // Images are not needed for geometry: keep them encoded.
        ImportResult r = SceneImporter::load(path, ImageDecoding::Deferred);
        if (!r.ok) {
            *error = path + ": " + r.error;
            return false;
        }
        scene = std::move(r.scene);
    }
    const RenderScene rs = RenderSceneBuilder::build(scene);
    const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 1, 0));

    BenchScene s;
    s.name = (path == ":default" ? std::string("default") : std::filesystem::path(path).filename().string()) +
             spec.substr(path.size());
    s.triangles.reserve(rs.triangleCount());
    for (const RenderInstance& inst : rs.instances) {
        const glm::mat4 world = rotation * inst.world;
        const RenderMesh& mesh = rs.meshes[inst.mesh];
        for (std::uint32_t p = mesh.firstPrimitive; p < mesh.firstPrimitive + mesh.primitiveCount; ++p) {
            const RenderPrimitive& prim = rs.primitives[p];
            auto vertex = [&](std::uint32_t k) {
                const std::uint32_t index = rs.indices[prim.firstIndex + k];
                return glm::vec3(world * glm::vec4(rs.vertices[std::size_t(prim.baseVertex + std::int64_t(index))].position, 1.0f));
            };
            for (std::uint32_t k = 0; k + 2 < prim.indexCount; k += 3)
                s.triangles.push_back({vertex(k), vertex(k + 1), vertex(k + 2)});
        }
    }
    s.lo = glm::vec3(INFINITY);
    s.hi = glm::vec3(-INFINITY);
    for (const BvhTriangle& t : s.triangles)
        for (const glm::vec3& v : {t.v0, t.v1, t.v2})
            if (finite(v)) {
                s.lo = glm::min(s.lo, v);
                s.hi = glm::max(s.hi, v);
            }
    if (s.triangles.empty() || !(s.lo.x <= s.hi.x)) {
        *error = spec + ": no triangles";
        return false;
    }
    *out = std::move(s);
    return true;
}

} // namespace lucent
