#include "EmbreeRayTracer.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace lucent {

EmbreeRayTracer::EmbreeRayTracer(RTCDevice device, std::span<const BvhTriangle> triangles, RTCBuildQuality quality)
{
    std::vector<std::uint32_t> kept;
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        const BvhTriangle& t = triangles[i];
        bool ok = true;
        for (const glm::vec3& v : {t.v0, t.v1, t.v2})
            ok = ok && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
        if (ok)
            kept.push_back(i);
    }
    scene_ = rtcNewScene(device);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_NONE);
    rtcSetSceneBuildQuality(scene_, quality);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, quality);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * kept.size()));
    auto* indices = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), kept.size()));
    for (std::size_t k = 0; k < kept.size(); ++k) {
        const BvhTriangle& t = triangles[kept[k]];
        const glm::vec3* v[3] = {&t.v0, &t.v1, &t.v2};
        for (int j = 0; j < 3; ++j) {
            vertices[9 * k + 3 * j + 0] = v[j]->x;
            vertices[9 * k + 3 * j + 1] = v[j]->y;
            vertices[9 * k + 3 * j + 2] = v[j]->z;
            indices[3 * k + j] = std::uint32_t(3 * k + j);
        }
    }
    rtcCommitGeometry(geom);
    // primIDs index the kept list; keptTriangles_ maps them back to triangle indices.
    rtcAttachGeometryByID(scene_, geom, 0);
    rtcReleaseGeometry(geom);
    keptTriangles_ = std::move(kept);
    const auto start = std::chrono::steady_clock::now();
    rtcCommitScene(scene_);
    commitMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
        throw std::runtime_error("Embree could not build the scene");
}

EmbreeRayTracer::~EmbreeRayTracer()
{
    if (scene_)
        rtcReleaseScene(scene_);
}

bool EmbreeRayTracer::intersect(const BvhRay& ray, BvhHit& hit) const
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh;
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.direction.x;
    rh.ray.dir_y = ray.direction.y;
    rh.ray.dir_z = ray.direction.z;
    rh.ray.tnear = ray.tMin;
    rh.ray.tfar = std::min(ray.tMax, hit.t);
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        return false;
    hit.t = rh.ray.tfar;
    hit.u = rh.hit.u;
    hit.v = rh.hit.v;
    hit.triangle = keptTriangles_[rh.hit.primID];
    return true;
}

} // namespace lucent
