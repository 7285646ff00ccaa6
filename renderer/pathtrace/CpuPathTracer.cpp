#include "CpuPathTracer.h"

#include "Medium.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>

namespace lucent {

namespace {

using namespace lucent::shared;

constexpr int kFilterTable = 256;
constexpr int kFilterInverse = 1024;
/// Alpha-blended and masked surfaces a ray may pass through before it counts as absorbed.
constexpr int kMaxTransparentHits = 64;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

CpuPathTracer::CpuPathTracer(const PathTraceScene& scene, const RenderCamera& camera, int width, int height,
                             const PathTraceSettings& settings)
    : scene_(scene), camera_(camera), cameraToWorld_(glm::inverse(camera.view)), settings_(settings), film_(width, height, settings.traversalHeat)
{
    settings_.tileSize = std::max(settings_.tileSize, 1);
    tilesX_ = (width + settings_.tileSize - 1) / settings_.tileSize;
    tilesY_ = (height + settings_.tileSize - 1) / settings_.tileSize;
    pass_.resize(std::size_t(width) * height);
    // Tabulated CDF of the Blackman-Harris window for filter importance sampling: each sample
    // lands where the filter puts it with weight 1, so pixels stay plain averages.
    filterCdf_.resize(kFilterTable);
    double sum = 0.0;
    for (int i = 0; i < kFilterTable; ++i) {
        double t = (i + 0.5) / kFilterTable;
        double w = 0.35875 - 0.48829 * std::cos(2 * M_PI * t) + 0.14128 * std::cos(4 * M_PI * t) - 0.01168 * std::cos(6 * M_PI * t);
        sum += w;
        filterCdf_[i] = float(sum);
    }
    for (float& c : filterCdf_)
        c /= float(sum);
    // Inverted once into a table read by linear interpolation: no search per camera ray.
    filterInverse_.resize(kFilterInverse + 1);
    for (int k = 0; k <= kFilterInverse; ++k) {
        float u = float(k) / kFilterInverse;
        auto it = std::lower_bound(filterCdf_.begin(), filterCdf_.end(), u);
        int i = std::min(int(it - filterCdf_.begin()), kFilterTable - 1);
        float lo = i ? filterCdf_[i - 1] : 0.0f;
        float span = filterCdf_[i] - lo;
        float f = span > 0.0f ? std::clamp((u - lo) / span, 0.0f, 1.0f) : 0.5f;
        filterInverse_[k] = ((float(i) + f) / kFilterTable - 0.5f) * settings_.filterWidth;
    }
}

float CpuPathTracer::sampleFilter(float u) const
{
    if (settings_.filter == PixelFilter::Box)
        return u - 0.5f;
    float x = u * kFilterInverse;
    int k = std::min(int(x), kFilterInverse - 1);
    return glm::mix(filterInverse_[k], filterInverse_[k + 1], x - float(k));
}

bool CpuPathTracer::renderPass()
{
    cancelled_.store(false, std::memory_order_relaxed);
    nextTile_.store(0);
    const std::uint32_t pass = std::uint32_t(film_.samples());
    int threads = settings_.threads > 0 ? settings_.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min(threads, tilesX_ * tilesY_);
    std::vector<std::uint64_t> rays(threads, 0);
    auto work = [&](int t) {
        // Counted in a local and stored once: the threads' slots share a cache line, and an
        // increment there per ray cost 5% of FlightHelmet's time in line transfers.
        std::uint64_t counted = 0;
        for (int tile; (tile = nextTile_.fetch_add(1)) < tilesX_ * tilesY_;) {
            if (cancelled_.load(std::memory_order_relaxed))
                break;
            renderTile(tile, pass, counted);
        }
        rays[t] = counted;
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(work, t);
    work(0);
    for (std::thread& th : pool)
        th.join();
    if (cancelled_.load(std::memory_order_relaxed))
        return false;
    for (int y = 0; y < film_.height(); ++y)
        for (int x = 0; x < film_.width(); ++x) {
            const PixelSample& s = pass_[std::size_t(y) * film_.width() + x];
            film_.add(x, y, s.radiance, s.albedo, s.normal, s.depth);
            film_.addHeat(x, y, float(s.heat.nodes), float(s.heat.triangles));
            film_.addEmission(x, y, s.emission);
        }
    film_.finishPass();
    for (std::uint64_t r : rays)
        rays_ += r;
    return true;
}

float CpuPathTracer::transmittance(BvhRay ray, std::uint64_t& rays) const
{
    ++rays;
    if (!scene_.hasAlphaMaterials())
        return scene_.bvh().intersectAny(ray) ? 0.0f : 1.0f;
    // Opaque meshes first, by any-hit: most shadow rays end there, or pass freely.
    ++rays;
    if (scene_.bvh().intersectAny(ray, scene_.alphaMeshes(), false))
        return 0.0f;
    // Alpha-blended and masked surfaces let the shadow ray through by their opacity (the
    // expectation of the camera rays' stochastic pass-through, without its noise).
    float t = 1.0f;
    for (int i = 0; i <= kMaxTransparentHits; ++i) {
        SceneBvhHit hit;
        if (!scene_.bvh().intersectClosest(ray, hit, scene_.alphaMeshes(), true))
            return t;
        PathTraceSurface s;
        scene_.surface(hit, s);
        t *= 1.0f - s.opacity;
        if (t <= 0.0f)
            return 0.0f;
        // Continue from just past the hit: the remaining distance shrinks accordingly.
        glm::vec3 side = glm::dot(ray.direction, hit.normal) > 0.0f ? hit.normal : -hit.normal;
        glm::vec3 next = offsetRay(hit.position, side, hit.positionScale);
        if (std::isfinite(ray.tMax))
            ray.tMax -= glm::dot(next - ray.origin, ray.direction);
        ray.origin = next;
        ++rays;
        if (!(ray.tMax > 0.0f))
            return t;
    }
    return 0.0f;
}

void CpuPathTracer::countHeat(const BvhRay& ray, BvhTraversalStats& heat) const
{
    SceneBvhHit unused;
    scene_.bvh().intersectClosest(ray, unused, heat);
}

void CpuPathTracer::renderTile(int tile, std::uint32_t pass, std::uint64_t& rays)
{
    int ts = settings_.tileSize;
    int x0 = (tile % tilesX_) * ts, y0 = (tile / tilesX_) * ts;
    int x1 = std::min(x0 + ts, film_.width()), y1 = std::min(y0 + ts, film_.height());
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            pass_[std::size_t(y) * film_.width() + x] = tracePixel(x, y, pass, rays);
}

CpuPathTracer::PixelSample CpuPathTracer::tracePixel(int x, int y, std::uint32_t pass, std::uint64_t& rays) const
{
    const int width = film_.width(), height = film_.height();
    const std::uint32_t pixel = std::uint32_t(y) * std::uint32_t(width) + std::uint32_t(x);
    PixelSample out;

    // Camera ray: filter offset, then pinhole or thin lens in camera space (looking down -z).
    const std::uint32_t seed = settings_.seed;
    glm::vec2 filterU = stratified2D(pass, sampleKey(pixel, PT_CAMERA_BOUNCE, PT_PAIR_FILTER, seed));
    float fx = float(x) + 0.5f + sampleFilter(filterU.x);
    float fy = float(y) + 0.5f + sampleFilter(filterU.y);
    float aspect = float(width) / float(height);
    float ndcX = 2.0f * fx / float(width) - 1.0f;
    float ndcY = 1.0f - 2.0f * fy / float(height);
    glm::vec3 origin(0.0f), dir;
    if (camera_.orthographic) {
        origin = glm::vec3(ndcX * camera_.ymag * aspect, ndcY * camera_.ymag, 0.0f);
        dir = glm::vec3(0.0f, 0.0f, -1.0f);
    } else {
        float th = std::tan(0.5f * camera_.yfov);
        dir = glm::normalize(glm::vec3(ndcX * th * aspect, ndcY * th, -1.0f));
        if (settings_.apertureRadius > 0.0f) {
            glm::vec2 lens = sampleDisk(stratified2D(pass, sampleKey(pixel, PT_CAMERA_BOUNCE, PT_PAIR_LENS, seed))) * settings_.apertureRadius;
            glm::vec3 focus = dir * (settings_.focusDistance / -dir.z);
            origin = glm::vec3(lens, 0.0f);
            dir = glm::normalize(focus - origin);
        }
    }
    BvhRay ray;
    ray.origin = glm::vec3(cameraToWorld_ * glm::vec4(origin, 1.0f));
    ray.direction = glm::normalize(glm::mat3(cameraToWorld_) * dir);

    const SceneBvh& bvh = scene_.bvh();
    glm::vec3 L(0.0f), throughput(1.0f);
    float prevPdf = 0.0f;
    bool prevDelta = true; // the camera ray: emission it hits is not light sampled
    Medium medium = airMedium(); // KHR_materials_volume: where the ray travels (shared/Medium.h)
    int transparentHits = 0;
    auto contribute = [&](const glm::vec3& c, bool indirect) {
        glm::vec3 v = c;
        if (!finite(v))
            return;
        if (indirect && settings_.clampIndirect > 0.0f) {
            float m = maxComponent(v);
            if (m > settings_.clampIndirect)
                v *= settings_.clampIndirect / m;
        }
        L += v;
    };

    for (int depth = 0;;) {
        // Surfaces passed through (blended ones light the path too) get vertices of their own.
        const std::uint32_t vertexKey = vertexSampleKey(pixel, transparentVertex(depth, transparentHits), seed);
        const auto vertexSample = [&](std::uint32_t pair) { return stratified2D(pass, pairSampleKey(vertexKey, pair)); };
        SceneBvhHit hit;
        ++rays;
        if (depth == 0 && settings_.traversalHeat)
            countHeat(ray, out.heat);
        if (!bvh.intersectClosest(ray, hit)) {
            // Escaping from inside an absorbing volume (an open mesh) keeps only the clear channels.
            throughput *= mediumTransmittance(medium.current, INFINITY);
            const glm::vec3& env = scene_.environment();
            if (maxComponent(env) > 0.0f) {
                float w = prevDelta ? 1.0f : powerHeuristic(prevPdf, scene_.environmentPdf(ray.direction));
                contribute(throughput * scene_.environmentRadiance(ray.direction) * w, depth >= 2);
            }
            break;
        }
        // Beer-Lambert absorption along the segment just traced.
        throughput *= mediumTransmittance(medium.current, hit.t);
        PathTraceSurface s;
        scene_.surface(hit, s);
        // Partial coverage (alpha blend): the surface's own light, its emission and what light
        // sampling finds there, counts by its opacity on every path that meets it; the path then
        // goes on through it or off it, chosen by opacity. The expectation is the same as
        // choosing first, but a glint on a faint surface no longer comes at 1/opacity of its worth
        // on few paths: FlightHelmet's lenses (opacity 0.14, a sun glint of 181 on one sample)
        // held most of its error at high sample counts.
        const bool passThrough = s.opacity < 1.0f && vertexSample(PT_PAIR_OPACITY + std::uint32_t(transparentHits)).x >= s.opacity;
        const float coverage = std::clamp(s.opacity, 0.0f, 1.0f);
        const auto goThrough = [&] {
            // Stochastic transparency: straight on; not a bounce.
            ray.origin = offsetRay(hit.position, glm::dot(ray.direction, hit.normal) > 0.0f ? hit.normal : -hit.normal, hit.positionScale);
            return ++transparentHits <= kMaxTransparentHits;
        };
        if (passThrough && coverage <= 0.0f) {
            if (!goThrough())
                break;
            continue;
        }
        glm::vec3 wo = -ray.direction;
        bool front = glm::dot(wo, hit.normal) > 0.0f;
        glm::vec3 ng = front ? hit.normal : -hit.normal;
        glm::vec3 ns = front ? s.shadingNormal : -s.shadingNormal;
        if (depth == 0 && !passThrough) {
            out.albedo = s.baseColor;
            out.normal = ns;
            out.depth = hit.t;
        }
        if (maxComponent(s.emission) > 0.0f && (front || s.doubleSided)) {
            float w = 1.0f;
            if (!prevDelta)
                w = powerHeuristic(prevPdf, scene_.emissivePdf(hit.material, hit.t, glm::dot(wo, ng)));
            contribute(throughput * s.emission * (w * coverage), depth >= 2);
            if (depth == 0 && finite(throughput * s.emission))
                out.emission += throughput * s.emission * coverage;
        }
        if (s.unlit || depth > settings_.maxBounces) {
            if (s.unlit) {
                // KHR_materials_unlit: the base colour is what the surface shows, whatever lights it.
                contribute(throughput * s.baseColor * coverage, depth >= 2);
                if (depth == 0)
                    out.emission += throughput * s.baseColor * coverage;
            }
            // Not shaded further: a passed surface still lets the path on.
            if (passThrough && goThrough())
                continue;
            break;
        }

        // Shading frame on wo's side. A normal map or interpolated normal may tilt the shading
        // normal away from wo: bend it back just enough that wo is above it.
        float won = glm::dot(wo, ns);
        if (won < 0.01f)
            ns = glm::normalize(ns + wo * (0.01f - won));
        glm::vec3 tx, ty;
        orthonormalBasis(ns, tx, ty);
        auto toLocal = [&](const glm::vec3& v) { return glm::vec3(glm::dot(v, tx), glm::dot(v, ty), glm::dot(v, ns)); };
        BsdfInputs m;
        m.baseColor = s.baseColor;
        m.metallic = s.metallic;
        m.alpha = std::max(s.roughness * s.roughness, BSDF_MIN_ALPHA);
        m.eta = s.transmission > 0.0f && !front && !s.thinWalled ? 1.0f / s.ior : s.ior;
        m.specularColor = s.specularColor;
        m.specularWeight = s.specularWeight;
        m.transmission = s.transmission;
        m.thinWalled = s.thinWalled;
        glm::vec3 woL = toLocal(wo);

        // Next-event estimation: every punctual light (or one of many), then one area light.
        const glm::vec2 select = vertexSample(PT_PAIR_SELECT);
        const glm::vec2 lightPoint = vertexSample(PT_PAIR_LIGHT);
        auto shadeLight = [&](const PathTraceLightSample& ls) {
            glm::vec3 wiL = toLocal(ls.direction);
            float cosGeo = glm::dot(ls.direction, ng);
            // The shading and the geometric normal must agree on the side wi leaves from, or
            // light would leak through the surface.
            if ((wiL.z > 0.0f) != (cosGeo > 0.0f) || cosGeo == 0.0f)
                return;
            float bsdfPdf = 0.0f;
            glm::vec3 f = bsdfEval(m, woL, wiL, bsdfPdf);
            if (!(maxComponent(f) > 0.0f))
                return;
            glm::vec3 c = throughput * f * (std::abs(wiL.z) * coverage) * ls.radiance;
            if (!ls.delta)
                c *= powerHeuristic(ls.pdf, bsdfPdf) / ls.pdf;
            BvhRay shadow;
            shadow.origin = offsetRay(hit.position, cosGeo > 0.0f ? ng : -ng, hit.positionScale);
            shadow.direction = ls.direction;
            shadow.tMax = INFINITY;
            if (!std::isinf(ls.distance)) {
                // Aimed from the moved origin at the light point and stopped short of it by the
                // light's own offset: from the unmoved point, a ray starting close to the
                // light's plane would run past the light and hit the light itself.
                const glm::vec3 target = hit.position + ls.direction * ls.distance;
                const glm::vec3 toLight = target - shadow.origin;
                const float length = glm::length(toLight);
                shadow.direction = toLight / length;
                shadow.tMax = length - glm::distance(offsetRay(target, shadow.direction, ls.offsetScale), target);
            }
            float visible = shadow.tMax > 0.0f ? transmittance(shadow, rays) : 1.0f;
            // Shadow rays stop at transmissive surfaces, so the one medium on wi's side absorbs
            // along all of it (a light inside a volume).
            const Medium across = mediumAfter(medium, cosGeo < 0.0f, front, s.thinWalled, s.attenuation);
            if (visible > 0.0f)
                contribute(c * visible * mediumTransmittance(across.current, shadow.tMax), depth >= 1);
        };
        PathTraceLightSample ls;
        // Drawn only when it is used: samples cost as much as a few BVH nodes.
        const float punctualU = scene_.punctualLightCount() > std::size_t(PathTraceScene::kAllPunctualLights)
                                    ? vertexSample(PT_PAIR_PUNCTUAL).x
                                    : 0.0f;
        for (int k = 0, n = scene_.punctualSampleCount(); k < n; ++k)
            if (scene_.samplePunctualLight(k, punctualU, hit.position, ls))
                shadeLight(ls);
        if (scene_.sampleAreaLight(hit.position, glm::vec3(select.x, lightPoint.x, lightPoint.y), ls))
            shadeLight(ls);

        if (passThrough) {
            if (!goThrough())
                break;
            continue;
        }

        // Continue by sampling the BSDF.
        glm::vec3 wiL;
        float pdf = 0.0f;
        const glm::vec2 direction = vertexSample(PT_PAIR_BSDF);
        glm::vec3 weight = bsdfSample(m, woL, glm::vec3(select.y, direction.x, direction.y), wiL, pdf);
        if (!(pdf > 0.0f) || !(maxComponent(weight) > 0.0f) || !finite(weight))
            break;
        glm::vec3 wi = glm::normalize(tx * wiL.x + ty * wiL.y + ns * wiL.z);
        float cosGeo = glm::dot(wi, ng);
        if ((wiL.z > 0.0f) != (cosGeo > 0.0f) || cosGeo == 0.0f)
            break;
        throughput *= weight;
        prevPdf = pdf;
        prevDelta = false;
        medium = mediumAfter(medium, cosGeo < 0.0f, front, s.thinWalled, s.attenuation);
        ray.origin = offsetRay(hit.position, cosGeo > 0.0f ? ng : -ng, hit.positionScale);
        ray.direction = wi;
        ++depth;
        if (settings_.russianRouletteDepth >= 0 && depth > settings_.russianRouletteDepth) {
            // sqrt (as Cycles does): paths end later and survivors gain less weight. With p =
            // throughput, the Cornell box's rare paths through the slit under the ceiling came
            // back 3x amplified: 128 spp relMSE 0.0315 -> 0.0233 (4 seeds) for 5% more time.
            float p = std::min(std::sqrt(maxComponent(throughput)), 0.95f);
            // The next vertex's key (depth has moved on), as the GPU backend draws it.
            if (stratified2D(pass, sampleKey(pixel, std::uint32_t(depth), PT_PAIR_ROULETTE, seed)).x >= p)
                break;
            throughput /= p;
        }
    }
    out.radiance = glm::max(L, glm::vec3(0.0f));
    return out;
}

} // namespace lucent
