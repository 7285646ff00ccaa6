#include "PathTraceScene.h"

#include "DefaultMaterial.h"

#include <algorithm>
#include <cmath>

namespace lucent {

namespace {

constexpr int kGlNearest = 0x2600;
constexpr int kGlClampToEdge = 0x812F;
constexpr int kGlMirroredRepeat = 0x8370;

int wrapTexel(int i, int n, int mode)
{
    if (mode == kGlClampToEdge)
        return std::clamp(i, 0, n - 1);
    // sampleTexture reduces coordinates to [0, 2) first, so texels come within two periods of
    // the image: those without a division (two a coordinate were a tenth of the path tracer's
    // texture time), the rest by the modulo.
    if (mode == kGlMirroredRepeat) {
        const int period = 2 * n;
        const int m = i >= 0 && i < period ? i : ((i % period) + period) % period;
        return m < n ? m : period - 1 - m;
    }
    if (i >= 0 && i < n)
        return i;
    if (i >= n && i - n < n)
        return i - n;
    return ((i % n) + n) % n;
}

float lum(const glm::vec3& c) { return shared::luminance(c); }

} // namespace

PathTraceScene::PathTraceScene(const RenderScene& scene, const SceneBvh& bvh, const PathTraceSettings& settings)
    : scene_(scene), bvh_(bvh)
{
    for (int i = 0; i < 256; ++i) {
        float c = float(i) / 255.0f;
        srgbToLinear_[i] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
    }
    environment_ = settings.environment.value_or(scene.skyAmbient);
    if (const EnvironmentMap* map = settings.environmentMap.get()) {
        // A uniform map keeps the constant path (cosine sampling about the normal suits it
        // better than the map's uniform sphere); an image stands in by its mean for the power
        // estimate below, and is sampled by its own distribution.
        environment_ = map->isConstant() ? map->constantRadiance() : map->isBlack() ? glm::vec3(0.0f) : map->meanRadiance();
        if (!map->isConstant() && !map->isBlack())
            environmentMap_ = settings.environmentMap;
    }
    for (const shared::GpuMaterial& m : scene.materials)
        hasAlpha_ |= m.alphaMode != ALPHA_OPAQUE;

    frames_.reserve(scene.instances.size());
    for (const RenderInstance& inst : scene.instances) {
        glm::mat3 linear(inst.world);
        frames_.push_back({linear, glm::transpose(glm::inverse(linear))});
    }

    // Emission weight per material: the factor's luminance times the emissive texture's mean
    // luminance, so a triangle is picked in proportion to the power it (roughly) emits.
    emissionWeight_.assign(scene.materials.size(), 0.0f);
    for (std::size_t mi = 0; mi < scene.materials.size(); ++mi) {
        const shared::GpuMaterial& m = scene.materials[mi];
        glm::vec3 e(m.emissive);
        float w = lum(e) + 1e-4f * shared::maxComponent(e);
        if (w > 0.0f && m.emissiveTexture >= 0 && m.emissiveTexture < int(scene.textures.size())) {
            const RenderTexture& t = scene.textures[m.emissiveTexture];
            double sum = 0.0;
            std::size_t n = std::size_t(t.width) * t.height;
            for (std::size_t p = 0; t.data && p < n; ++p) {
                const std::uint8_t* px = t.data + p * 4;
                auto ch = [&](int c) { return t.srgb ? srgbToLinear_[px[c]] : px[c] / 255.0f; };
                sum += lum(glm::vec3(ch(0), ch(1), ch(2)));
            }
            // A dark-looking texture may still emit somewhere: keep a floor so pdf > 0 there.
            w *= std::max(float(n ? sum / double(n) : 1.0), 1e-3f);
        }
        emissionWeight_[mi] = w;
    }

    std::vector<double> power;
    for (std::uint32_t ii = 0; ii < scene.instances.size(); ++ii) {
        const RenderInstance& inst = scene.instances[ii];
        if (inst.mesh >= bvh.blases().size() || !bvh.blases()[inst.mesh].built)
            continue;
        const SceneBlas& blas = bvh.blases()[inst.mesh];
        float mirror = glm::determinant(frames_[ii].linear) < 0.0f ? -1.0f : 1.0f;
        for (std::uint32_t t = 0; t < blas.triangles.size(); ++t) {
            std::uint32_t prim = blas.primitiveOf[t];
            std::int32_t material = scene.primitives[prim].material;
            if (material < 0 || material >= int(emissionWeight_.size()) || emissionWeight_[material] <= 0.0f)
                continue;
            const BvhTriangle& tri = blas.triangles[t];
            glm::vec3 p0 = glm::vec3(inst.world * glm::vec4(tri.v0, 1.0f));
            glm::vec3 p1 = glm::vec3(inst.world * glm::vec4(tri.v1, 1.0f));
            glm::vec3 p2 = glm::vec3(inst.world * glm::vec4(tri.v2, 1.0f));
            glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
            float area2 = glm::length(c);
            if (!(area2 > 0.0f) || !std::isfinite(area2))
                continue;
            emissive_.push_back({p0, p1 - p0, p2 - p0, c / area2 * mirror, ii, inst.mesh, t, material});
            power.push_back(double(emissionWeight_[material]) * 0.5 * area2);
        }
    }
    double total = 0.0;
    for (double p : power)
        total += p;
    emissiveTotal_ = float(total);
    emissiveCdf_.resize(power.size());
    double run = 0.0;
    for (std::size_t i = 0; i < power.size(); ++i) {
        run += power[i];
        emissiveCdf_[i] = float(run / total);
    }
    if (!emissiveCdf_.empty())
        emissiveCdf_.back() = 1.0f;

    if (!scene.defaultLight || scene.useStandInSun() || settings.defaultLightWithEmission)
        lights_ = scene.lights;

    // Emission or an image environment by the power each brings into the scene: a Lambertian
    // emitter of luminance L and area A emits pi L A; a uniform sky of luminance L pours pi L
    // into every unit of area facing it, over about the scene's cross-section pi R^2. An
    // estimate only (an enclosed room sees less sky), but a wrong estimate costs noise, never
    // bias. A constant sky is not light sampled at all: its light sample would be drawn by the
    // cosine about the normal, as the BSDF's own continuation ray already is for a diffuse
    // surface (and better for a glossy one), so its shadow ray paid for a second look in the
    // same directions. Left to BSDF sampling, FlightHelmet (sun and sky 0.2) traces 23-32% more
    // samples in the same time, at 12-22% lower relMSE at 2, 6 and 18 s.
    const bool sky = environmentMap_ && shared::maxComponent(environment_) > 0.0f;
    if (!emissive_.empty() && sky) {
        float radius = 1.0f;
        if (!bvh.tlas().nodes.empty()) {
            const shared::GpuBvhNode& root = bvh.tlas().nodes[0];
            float r = 0.5f * glm::length(root.max - root.min);
            if (r > 0.0f && std::isfinite(r))
                radius = r;
        }
        double emitted = M_PI * double(emissiveTotal_);
        double skyPower = M_PI * double(lum(environment_) + 1e-4f * shared::maxComponent(environment_)) * M_PI * double(radius) * radius;
        // Neither side is starved: each keeps at least 10% of the samples.
        emissiveSelect_ = float(std::clamp(emitted / (emitted + skyPower), 0.1, 0.9));
    } else {
        emissiveSelect_ = emissive_.empty() ? 0.0f : 1.0f;
    }
}

glm::vec4 PathTraceScene::sampleTexture(int index, glm::vec2 uv) const
{
    if (index < 0 || index >= int(scene_.textures.size()))
        return glm::vec4(1.0f);
    const RenderTexture& t = scene_.textures[index];
    if (!t.data || t.width <= 0 || t.height <= 0)
        return glm::vec4(1.0f);
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y))
        uv = glm::vec2(0.0f);
    // x and y wrapped already: the bilinear footprint wraps its two columns and two rows once.
    auto texel = [&](int x, int y) {
        const std::uint8_t* p = t.data + (std::size_t(y) * t.width + x) * 4;
        if (t.srgb)
            return glm::vec4(srgbToLinear_[p[0]], srgbToLinear_[p[1]], srgbToLinear_[p[2]], p[3] / 255.0f);
        return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
    };
    // Keep the coordinates small before converting to texels (repeat is periodic anyway).
    if (t.wrapS != kGlClampToEdge)
        uv.x -= 2.0f * std::floor(uv.x * 0.5f);
    if (t.wrapT != kGlClampToEdge)
        uv.y -= 2.0f * std::floor(uv.y * 0.5f);
    uv = glm::clamp(uv, glm::vec2(-4.0f), glm::vec2(4.0f));
    float x = uv.x * float(t.width) - 0.5f, y = uv.y * float(t.height) - 0.5f;
    if (t.magFilter == kGlNearest)
        return texel(wrapTexel(int(std::floor(x + 0.5f)), t.width, t.wrapS), wrapTexel(int(std::floor(y + 0.5f)), t.height, t.wrapT));
    float fx = std::floor(x), fy = std::floor(y);
    int x0 = int(fx), y0 = int(fy);
    float ax = x - fx, ay = y - fy;
    const int xa = wrapTexel(x0, t.width, t.wrapS), xb = wrapTexel(x0 + 1, t.width, t.wrapS);
    const int ya = wrapTexel(y0, t.height, t.wrapT), yb = wrapTexel(y0 + 1, t.height, t.wrapT);
    return glm::mix(glm::mix(texel(xa, ya), texel(xb, ya), ax), glm::mix(texel(xa, yb), texel(xb, yb), ax), ay);
}

glm::vec2 PathTraceScene::slotUv(const shared::GpuMaterial& m, int slot, glm::vec2 uv0, glm::vec2 uv1) const
{
    glm::vec3 uv(((m.uvSets >> slot) & 1) ? uv1 : uv0, 1.0f);
    return {glm::dot(glm::vec3(m.uvTransform[slot * 2]), uv), glm::dot(glm::vec3(m.uvTransform[slot * 2 + 1]), uv)};
}

void PathTraceScene::interpolate(std::uint32_t instance, std::uint32_t mesh, std::uint32_t meshTriangle, float u, float v,
                                 PathTraceSurface& s, glm::vec3 ng) const
{
    const SceneBlas& blas = bvh_.blases()[mesh];
    const glm::uvec3 vi = blas.triangleVertices[meshTriangle];
    const RenderVertex& a = scene_.vertices[vi.x];
    const RenderVertex& b = scene_.vertices[vi.y];
    const RenderVertex& c = scene_.vertices[vi.z];
    float w = 1.0f - u - v;
    glm::vec2 uv0 = w * a.uv + u * b.uv + v * c.uv;
    glm::vec2 uv1 = w * a.uv1 + u * b.uv1 + v * c.uv1;
    glm::vec4 color = w * a.color + u * b.color + v * c.color;
    const InstanceFrame& f = frames_[instance];
    s.geometricNormal = ng;
    glm::vec3 n = f.normal * (w * a.normal + u * b.normal + v * c.normal);
    float nl = glm::dot(n, n);
    n = nl > 1e-20f && std::isfinite(nl) ? n / std::sqrt(nl) : ng;
    // Interpolated normals face the winding's side; keep them on the geometric front.
    if (glm::dot(n, ng) < 0.0f)
        n = -n;

    std::int32_t mi = blas.materials.empty() ? -1 : scene_.primitives[blas.primitiveOf[meshTriangle]].material;
    const shared::GpuMaterial m =
        mi >= 0 && mi < int(scene_.materials.size()) ? scene_.materials[mi] : shared::gltfDefaultMaterial();
    glm::vec4 base = m.baseColorFactor * color;
    if (m.baseColorTexture >= 0)
        base *= sampleTexture(m.baseColorTexture, slotUv(m, TEXTURE_SLOT_BASE_COLOR, uv0, uv1));
    s.baseColor = glm::clamp(glm::vec3(base), glm::vec3(0.0f), glm::vec3(1.0f));
    s.opacity = m.alphaMode == ALPHA_OPAQUE ? 1.0f : m.alphaMode == ALPHA_MASK ? (base.a >= m.alphaCutoff ? 1.0f : 0.0f)
                                                                                : glm::clamp(base.a, 0.0f, 1.0f);
    s.metallic = m.metallic;
    s.roughness = m.roughness;
    if (m.metallicRoughnessTexture >= 0) {
        glm::vec4 mr = sampleTexture(m.metallicRoughnessTexture, slotUv(m, TEXTURE_SLOT_METALLIC_ROUGHNESS, uv0, uv1));
        s.roughness *= mr.y;
        s.metallic *= mr.z;
    }
    s.metallic = glm::clamp(s.metallic, 0.0f, 1.0f);
    s.roughness = glm::clamp(s.roughness, 0.0f, 1.0f);
    s.emission = glm::vec3(m.emissive);
    if (m.emissiveTexture >= 0 && shared::maxComponent(s.emission) > 0.0f)
        s.emission *= glm::vec3(sampleTexture(m.emissiveTexture, slotUv(m, TEXTURE_SLOT_EMISSIVE, uv0, uv1)));
    s.ior = std::max(m.specularIor.w, 1.0f);
    s.specularWeight = glm::clamp(m.specularWeight, 0.0f, 1.0f);
    // specularIor.rgb holds colour * factor; fresnel_mix wants the colour and the factor apart.
    s.specularColor = s.specularWeight > 0.0f ? glm::vec3(m.specularIor) / s.specularWeight : glm::vec3(1.0f);
    s.transmission = glm::clamp(m.transmission, 0.0f, 1.0f);
    s.thinWalled = !(m.volume.w > 0.0f);
    s.attenuation = s.thinWalled ? glm::vec3(0.0f) : glm::max(glm::vec3(m.volume), glm::vec3(0.0f));
    s.doubleSided = m.doubleSided != 0;
    s.unlit = m.unlit != 0;

    if (m.normalTexture >= 0) {
        glm::vec2 uv = slotUv(m, TEXTURE_SLOT_NORMAL, uv0, uv1);
        glm::vec3 tn = glm::vec3(sampleTexture(m.normalTexture, uv)) * 2.0f - 1.0f;
        tn.x *= m.normalScale;
        tn.y *= m.normalScale;
        glm::vec4 tan = w * a.tangent + u * b.tangent + v * c.tangent;
        glm::vec3 T, B;
        glm::vec3 tw = f.linear * glm::vec3(tan);
        if (glm::dot(glm::vec3(tan), glm::vec3(tan)) > 1e-12f) {
            T = tw - n * glm::dot(n, tw);
            B = glm::cross(n, T) * (tan.w < 0.0f ? -1.0f : 1.0f);
        } else {
            // No tangents: the triangle's own uv parameterisation gives the frame.
            glm::vec3 p0 = f.linear * a.position, p1 = f.linear * b.position, p2 = f.linear * c.position;
            glm::vec2 t0 = ((m.uvSets >> TEXTURE_SLOT_NORMAL) & 1) ? a.uv1 : a.uv;
            glm::vec2 t1 = ((m.uvSets >> TEXTURE_SLOT_NORMAL) & 1) ? b.uv1 : b.uv;
            glm::vec2 t2 = ((m.uvSets >> TEXTURE_SLOT_NORMAL) & 1) ? c.uv1 : c.uv;
            glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
            glm::vec2 d1 = t1 - t0, d2 = t2 - t0;
            float det = d1.x * d2.y - d1.y * d2.x;
            float sign = det < 0.0f ? -1.0f : 1.0f;
            T = (e1 * d2.y - e2 * d1.y) * sign;
            B = (e2 * d1.x - e1 * d2.x) * sign;
            T -= n * glm::dot(n, T);
            B -= n * glm::dot(n, B);
        }
        float tl = glm::dot(T, T), bl = glm::dot(B, B);
        if (tl > 1e-20f && bl > 1e-20f && std::isfinite(tl + bl)) {
            glm::vec3 mapped = T / std::sqrt(tl) * tn.x + B / std::sqrt(bl) * tn.y + n * tn.z;
            float ml = glm::dot(mapped, mapped);
            if (ml > 1e-20f && std::isfinite(ml))
                n = mapped / std::sqrt(ml);
        }
    }
    s.shadingNormal = n;
}

void PathTraceScene::surface(const SceneBvhHit& hit, PathTraceSurface& s) const
{
    s.position = hit.position;
    interpolate(hit.instance, hit.mesh, hit.meshTriangle, hit.u, hit.v, s, hit.normal);
}

glm::vec3 PathTraceScene::emissionAt(const EmissiveTriangle& t, glm::vec2 bary) const
{
    const shared::GpuMaterial& m = scene_.materials[t.material];
    glm::vec3 e(m.emissive);
    if (m.emissiveTexture < 0)
        return e;
    PathTraceSurface s;
    interpolate(t.instance, t.mesh, t.meshTriangle, bary.x, bary.y, s, t.normal);
    return s.emission;
}

float PathTraceScene::materialEmissionWeight(int material) const
{
    return material >= 0 && material < int(emissionWeight_.size()) ? emissionWeight_[material] : 0.0f;
}

int PathTraceScene::punctualSampleCount() const
{
    return int(lights_.size()) <= kAllPunctualLights ? int(lights_.size()) : 1;
}

bool PathTraceScene::samplePunctualLight(int k, float u, const glm::vec3& p, PathTraceLightSample& out) const
{
    float weight = 1.0f;
    if (int(lights_.size()) > kAllPunctualLights) {
        k = std::min(int(u * float(lights_.size())), int(lights_.size()) - 1);
        weight = float(lights_.size());
    }
    if (k < 0 || k >= int(lights_.size()))
        return false;
    const shared::GpuLight& l = lights_[k];
    int type = int(l.positionType.w);
    glm::vec3 color(l.colorIntensity);
    out.delta = true;
    out.pdf = 0.0f;
    if (type == LIGHT_DIRECTIONAL) {
        out.direction = -glm::normalize(glm::vec3(l.directionRange));
        out.distance = INFINITY;
        out.radiance = color * weight;
        return true;
    }
    glm::vec3 to = glm::vec3(l.positionType) - p;
    float d2 = glm::dot(to, to);
    if (!(d2 > 1e-12f))
        return false;
    float d = std::sqrt(d2);
    out.direction = to / d;
    out.distance = d;
    out.offsetScale = shared::maxComponent(glm::abs(glm::vec3(l.positionType)));
    float atten = 1.0f / d2;
    if (l.directionRange.w > 0.0f) {
        // glTF's recommended smooth window to zero at `range`, as the rasterizer applies it.
        float r = d / l.directionRange.w;
        atten *= glm::clamp(1.0f - r * r * r * r, 0.0f, 1.0f);
    }
    if (type == LIGHT_SPOT) {
        float cd = glm::dot(glm::normalize(glm::vec3(l.directionRange)), -out.direction);
        float t = glm::clamp((cd - l.cone.x) * l.cone.y, 0.0f, 1.0f);
        atten *= t * t;
    }
    out.radiance = color * atten * weight;
    return atten > 0.0f;
}

bool PathTraceScene::sampleAreaLight(const glm::vec3& p, const glm::vec3& u, PathTraceLightSample& out) const
{
    out.delta = false;
    if (u.x < emissiveSelect_) {
        // The same number, stretched back to [0, 1), picks the triangle: the point on it keeps
        // both stratified dimensions (u.y, u.z).
        float ue = std::min(u.x / emissiveSelect_, 0.99999994f);
        std::size_t i = std::size_t(std::lower_bound(emissiveCdf_.begin(), emissiveCdf_.end(), ue) - emissiveCdf_.begin());
        i = std::min(i, emissive_.size() - 1);
        const EmissiveTriangle& t = emissive_[i];
        glm::vec2 b = shared::sampleTriangle(glm::vec2(u.y, u.z));
        glm::vec3 q = t.p0 + b.x * t.e1 + b.y * t.e2;
        out.offsetScale = shared::maxComponent(glm::max(glm::abs(t.p0), glm::max(glm::abs(t.p0 + t.e1), glm::abs(t.p0 + t.e2))));
        glm::vec3 to = q - p;
        float d2 = glm::dot(to, to);
        if (!(d2 > 1e-12f))
            return false;
        float d = std::sqrt(d2);
        out.direction = to / d;
        out.distance = d;
        float cosLight = -glm::dot(out.direction, t.normal);
        if (cosLight <= 0.0f && !scene_.materials[t.material].doubleSided)
            return false;
        out.pdf = emissivePdf(t.material, d, cosLight);
        if (!(out.pdf > 0.0f) || !std::isfinite(out.pdf))
            return false;
        out.radiance = emissionAt(t, b);
        return true;
    }
    if (environmentMap_) {
        const EnvironmentMap::Sample e = environmentMap_->sample(glm::vec2(u.y, u.z));
        out.direction = e.direction;
        out.distance = INFINITY;
        out.radiance = e.radiance;
        out.pdf = (1.0f - emissiveSelect_) * e.pdf;
        return out.pdf > 0.0f;
    }
    return false; // a constant sky: BSDF sampling only (see the constructor)
}

float PathTraceScene::emissivePdf(int material, float distance, float cosLight) const
{
    float w = materialEmissionWeight(material);
    float c = std::abs(cosLight);
    if (emissive_.empty() || w <= 0.0f || c <= 0.0f)
        return 0.0f;
    return emissiveSelect_ * w / emissiveTotal_ * distance * distance / c;
}

float PathTraceScene::environmentPdf(const glm::vec3& dir) const
{
    if (!environmentMap_ || !(shared::maxComponent(environment_) > 0.0f))
        return 0.0f; // a constant sky is never light sampled
    return (1.0f - emissiveSelect_) * environmentMap_->pdf(dir);
}

glm::vec3 PathTraceScene::environmentRadiance(const glm::vec3& dir) const
{
    return environmentMap_ ? environmentMap_->radiance(dir) : environment_;
}

} // namespace lucent
