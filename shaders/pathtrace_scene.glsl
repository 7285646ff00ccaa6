// The scene as the GPU path tracer reads it (renderer/pathtrace/GpuPathTracer uploads it):
// surface lookups and light sampling written after PathTraceScene (C++) line by line, so both
// backends estimate the same integral with the shared BSDF and random numbers.
#ifndef LUCENT_PATHTRACE_SCENE_GLSL
#define LUCENT_PATHTRACE_SCENE_GLSL

#include "shared/BvhNode.h"
#include "shared/GpuSceneTypes.h"
#include "shared/GpuTypes.h"
#include "shared/DefaultMaterial.h"
#include "shared/Bsdf.h"
#include "shared/Medium.h"

layout(std430, binding = 0) readonly buffer BvhNodes { GpuBvhNode bvhNodes[]; };
layout(std430, binding = 1) readonly buffer BvhRefs { uint bvhTriangleRefs[]; };
layout(std430, binding = 2) readonly buffer BvhTriangles { float bvhTriangles[]; };
layout(std430, binding = 3) readonly buffer SceneEntries { SceneEntry sceneEntries[]; };
// RenderVertex as 18 floats: position, normal, uv, tangent, uv1, colour.
layout(std430, binding = 4) readonly buffer Vertices { float vertexData[]; };
// Per triangle in the concatenated BLAS order: its three vertex indices and material (-1: none).
layout(std430, binding = 5) readonly buffer Triangles { ivec4 triangleData[]; };
layout(std430, binding = 6) readonly buffer Materials { GpuMaterial materials[]; };
// Per texture two ivec4 (first texel, width, height, sRGB) and (wrap S, wrap T, mag filter, 0),
// then the texels of all textures, RGBA8 packed in one uint each.
layout(std430, binding = 7) readonly buffer Textures { ivec4 textureData[]; };
layout(std430, binding = 8) readonly buffer Texels { uint texels[]; };
layout(std430, binding = 9) readonly buffer Lights { GpuLight lights[]; };
// Per emissive triangle: p0, e1, e2, normal (xyz) and (entry, global triangle, material, 0).
struct EmissiveTriangle
{
    vec4 p0, e1, e2, normal;
    ivec4 owner;
};
layout(std430, binding = 10) readonly buffer Emissive { EmissiveTriangle emissive[]; };
// The emissive CDF (emissiveCount floats), then the emission weight per material.
layout(std430, binding = 11) readonly buffer Tables { float tables[]; };

uniform int materialCount;
uniform int textureCount;
uniform int lightCount;
uniform int emissiveCount;
uniform float emissiveSelect; // PathTraceScene::emissiveSelectProbability
uniform float emissiveTotal;
uniform vec3 environment;
// The image environment (EnvironmentMap): its table in `tables` from environmentBase on, laid
// out as shared/EnvironmentSampling.h reads it; environmentBase < 0: the constant above.
uniform int environmentBase;
uniform int environmentWidth;
uniform int environmentHeight;
uniform float environmentStrength;
uniform vec2 environmentRotation; // cos, sin
uniform int hasAlpha;

#define ENV_AT(i) tables[environmentBase + (i)]
#include "shared/EnvironmentSampling.h"

#include "scene_traversal.glsl"

#define PT_GL_NEAREST 0x2600
#define PT_GL_CLAMP_TO_EDGE 0x812F
#define PT_GL_MIRRORED_REPEAT 0x8370

struct Surface
{
    vec3 position, geometricNormal, shadingNormal, baseColor;
    float offsetScale; // the hit triangle's position scale (SceneBvhHit::positionScale)
    float opacity, metallic, roughness;
    vec3 emission;
    float ior;
    vec3 specularColor;
    float specularWeight, transmission;
    bool thinWalled;
    vec3 attenuation;
    bool doubleSided, unlit;
};

int wrapTexel(int i, int n, int mode)
{
    if (mode == PT_GL_CLAMP_TO_EDGE)
        return clamp(i, 0, n - 1);
    if (mode == PT_GL_MIRRORED_REPEAT) {
        int period = 2 * n;
        int m = ((i % period) + period) % period;
        return m < n ? m : period - 1 - m;
    }
    return ((i % n) + n) % n;
}

float srgbDecode(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

vec4 fetchTexel(ivec4 info, ivec4 modes, int x, int y)
{
    x = wrapTexel(x, info.y, modes.x);
    y = wrapTexel(y, info.z, modes.y);
    vec4 c = unpackUnorm4x8(texels[info.x + y * info.y + x]);
    if (info.w != 0)
        return vec4(srgbDecode(c.r), srgbDecode(c.g), srgbDecode(c.b), c.a);
    return c;
}

vec4 sampleTexture(int index, vec2 uv)
{
    if (index < 0 || index >= textureCount)
        return vec4(1.0);
    ivec4 info = textureData[2 * index], modes = textureData[2 * index + 1];
    if (info.y <= 0 || info.z <= 0)
        return vec4(1.0);
    if (isnan(uv.x) || isinf(uv.x) || isnan(uv.y) || isinf(uv.y))
        uv = vec2(0.0);
    if (modes.x != PT_GL_CLAMP_TO_EDGE)
        uv.x -= 2.0 * floor(uv.x * 0.5);
    if (modes.y != PT_GL_CLAMP_TO_EDGE)
        uv.y -= 2.0 * floor(uv.y * 0.5);
    uv = clamp(uv, vec2(-4.0), vec2(4.0));
    float x = uv.x * float(info.y) - 0.5, y = uv.y * float(info.z) - 0.5;
    if (modes.z == PT_GL_NEAREST)
        return fetchTexel(info, modes, int(floor(x + 0.5)), int(floor(y + 0.5)));
    float fx = floor(x), fy = floor(y);
    int x0 = int(fx), y0 = int(fy);
    float ax = x - fx, ay = y - fy;
    return mix(mix(fetchTexel(info, modes, x0, y0), fetchTexel(info, modes, x0 + 1, y0), ax),
               mix(fetchTexel(info, modes, x0, y0 + 1), fetchTexel(info, modes, x0 + 1, y0 + 1), ax), ay);
}

vec3 vertexVec3(int v, int at) { return vec3(vertexData[v * 18 + at], vertexData[v * 18 + at + 1], vertexData[v * 18 + at + 2]); }
vec2 vertexVec2(int v, int at) { return vec2(vertexData[v * 18 + at], vertexData[v * 18 + at + 1]); }
vec4 vertexVec4(int v, int at) { return vec4(vertexVec3(v, at), vertexData[v * 18 + at + 3]); }

vec2 slotUv(GpuMaterial m, int slot, vec2 uv0, vec2 uv1)
{
    vec3 uv = vec3(((m.uvSets >> slot) & 1) != 0 ? uv1 : uv0, 1.0);
    return vec2(dot(m.uvTransform[slot * 2].xyz, uv), dot(m.uvTransform[slot * 2 + 1].xyz, uv));
}

// PathTraceScene::interpolate: triangle `tri` (concatenated order) of entry `entry` at (u, v).
void interpolate(uint entry, uint tri, float u, float v, inout Surface s, vec3 ng)
{
    ivec4 t = triangleData[tri];
    int a = t.x, b = t.y, c = t.z;
    float w = 1.0 - u - v;
    vec2 uv0 = w * vertexVec2(a, 6) + u * vertexVec2(b, 6) + v * vertexVec2(c, 6);
    vec2 uv1 = w * vertexVec2(a, 12) + u * vertexVec2(b, 12) + v * vertexVec2(c, 12);
    vec4 color = w * vertexVec4(a, 14) + u * vertexVec4(b, 14) + v * vertexVec4(c, 14);
    mat3 linear = mat3(sceneEntries[entry].world);
    mat3 normalMatrix = mat3(sceneEntries[entry].toNormal);
    s.geometricNormal = ng;
    vec3 n = normalMatrix * (w * vertexVec3(a, 3) + u * vertexVec3(b, 3) + v * vertexVec3(c, 3));
    float nl = dot(n, n);
    n = nl > 1e-20 && !isinf(nl) && !isnan(nl) ? n / sqrt(nl) : ng;
    if (dot(n, ng) < 0.0)
        n = -n;

    int mi = t.w;
    GpuMaterial m = mi >= 0 && mi < materialCount ? materials[mi] : gltfDefaultMaterial();
    vec4 base = m.baseColorFactor * color;
    if (m.baseColorTexture >= 0)
        base *= sampleTexture(m.baseColorTexture, slotUv(m, TEXTURE_SLOT_BASE_COLOR, uv0, uv1));
    s.baseColor = clamp(base.rgb, vec3(0.0), vec3(1.0));
    s.opacity = m.alphaMode == ALPHA_OPAQUE ? 1.0 : m.alphaMode == ALPHA_MASK ? (base.a >= m.alphaCutoff ? 1.0 : 0.0)
                                                                             : clamp(base.a, 0.0, 1.0);
    s.metallic = m.metallic;
    s.roughness = m.roughness;
    if (m.metallicRoughnessTexture >= 0) {
        vec4 mr = sampleTexture(m.metallicRoughnessTexture, slotUv(m, TEXTURE_SLOT_METALLIC_ROUGHNESS, uv0, uv1));
        s.roughness *= mr.y;
        s.metallic *= mr.z;
    }
    s.metallic = clamp(s.metallic, 0.0, 1.0);
    s.roughness = clamp(s.roughness, 0.0, 1.0);
    s.emission = m.emissive.rgb;
    if (m.emissiveTexture >= 0 && maxComponent(s.emission) > 0.0)
        s.emission *= sampleTexture(m.emissiveTexture, slotUv(m, TEXTURE_SLOT_EMISSIVE, uv0, uv1)).rgb;
    s.ior = max(m.specularIor.w, 1.0);
    s.specularWeight = clamp(m.specularWeight, 0.0, 1.0);
    s.specularColor = s.specularWeight > 0.0 ? m.specularIor.rgb / s.specularWeight : vec3(1.0);
    s.transmission = clamp(m.transmission, 0.0, 1.0);
    s.thinWalled = !(m.volume.w > 0.0);
    s.attenuation = s.thinWalled ? vec3(0.0) : max(m.volume.rgb, vec3(0.0));
    s.doubleSided = m.doubleSided != 0;
    s.unlit = m.unlit != 0;

    if (m.normalTexture >= 0) {
        vec2 uv = slotUv(m, TEXTURE_SLOT_NORMAL, uv0, uv1);
        vec3 tn = sampleTexture(m.normalTexture, uv).rgb * 2.0 - 1.0;
        tn.x *= m.normalScale;
        tn.y *= m.normalScale;
        vec4 tan = w * vertexVec4(a, 8) + u * vertexVec4(b, 8) + v * vertexVec4(c, 8);
        vec3 T, B;
        vec3 tw = linear * tan.xyz;
        if (dot(tan.xyz, tan.xyz) > 1e-12) {
            T = tw - n * dot(n, tw);
            B = cross(n, T) * (tan.w < 0.0 ? -1.0 : 1.0);
        } else {
            // No tangents: the triangle's own uv parameterisation gives the frame.
            vec3 p0 = linear * vertexVec3(a, 0), p1 = linear * vertexVec3(b, 0), p2 = linear * vertexVec3(c, 0);
            int at = ((m.uvSets >> TEXTURE_SLOT_NORMAL) & 1) != 0 ? 12 : 6;
            vec2 t0 = vertexVec2(a, at), t1 = vertexVec2(b, at), t2 = vertexVec2(c, at);
            vec3 e1 = p1 - p0, e2 = p2 - p0;
            vec2 d1 = t1 - t0, d2 = t2 - t0;
            float det = d1.x * d2.y - d1.y * d2.x;
            float sgn = det < 0.0 ? -1.0 : 1.0;
            T = (e1 * d2.y - e2 * d1.y) * sgn;
            B = (e2 * d1.x - e1 * d2.x) * sgn;
            T -= n * dot(n, T);
            B -= n * dot(n, B);
        }
        float tl = dot(T, T), bl = dot(B, B);
        if (tl > 1e-20 && bl > 1e-20 && !isinf(tl + bl) && !isnan(tl + bl)) {
            vec3 mapped = T / sqrt(tl) * tn.x + B / sqrt(bl) * tn.y + n * tn.z;
            float ml = dot(mapped, mapped);
            if (ml > 1e-20 && !isinf(ml) && !isnan(ml))
                n = mapped / sqrt(ml);
        }
    }
    s.shadingNormal = n;
}

// The hit's world position, geometric normal (front side of the winding) and material lookups.
Surface surfaceAt(SceneHitInfo hit, vec3 origin, vec3 direction, out int material)
{
    SceneEntry e = sceneEntries[hit.entry];
    uint tri = e.offsets.z + hit.triangle;
    vec3 v0 = vec3(bvhTriangles[tri * 9u], bvhTriangles[tri * 9u + 1u], bvhTriangles[tri * 9u + 2u]);
    vec3 v1 = vec3(bvhTriangles[tri * 9u + 3u], bvhTriangles[tri * 9u + 4u], bvhTriangles[tri * 9u + 5u]);
    vec3 v2 = vec3(bvhTriangles[tri * 9u + 6u], bvhTriangles[tri * 9u + 7u], bvhTriangles[tri * 9u + 8u]);
    vec3 n = mat3(e.toNormal) * cross(v1 - v0, v2 - v0);
    float l = length(n);
    Surface s;
    // From the world-space corners, as SceneBvh: a few ulps off the plane whatever the distance.
    vec3 w0 = (e.world * vec4(v0, 1.0)).xyz, w1 = (e.world * vec4(v1, 1.0)).xyz, w2 = (e.world * vec4(v2, 1.0)).xyz;
    s.position = w0 + hit.u * (w1 - w0) + hit.v * (w2 - w0);
    s.offsetScale = maxComponent(max(max(abs(w0), abs(w1)), abs(w2)));
    vec3 ng = l > 0.0 ? n / l : vec3(0.0);
    interpolate(hit.entry, tri, hit.u, hit.v, s, ng);
    material = triangleData[tri].w;
    return s;
}

float materialEmissionWeight(int material)
{
    return material >= 0 && material < materialCount ? tables[emissiveCount + material] : 0.0;
}

float emissivePdf(int material, float distance, float cosLight)
{
    float w = materialEmissionWeight(material);
    float c = abs(cosLight);
    if (emissiveCount == 0 || w <= 0.0 || c <= 0.0)
        return 0.0;
    return emissiveSelect * w / emissiveTotal * distance * distance / c;
}

EnvironmentParams environmentParams()
{
    EnvironmentParams e;
    e.width = environmentWidth;
    e.height = environmentHeight;
    e.strength = environmentStrength;
    e.cosRotation = environmentRotation.x;
    e.sinRotation = environmentRotation.y;
    return e;
}

// PathTraceScene::environmentRadiance.
vec3 environmentRadiance(vec3 dir)
{
    return environmentBase >= 0 ? envRadiance(environmentParams(), dir) : environment;
}

// As PathTraceScene::environmentPdf: a constant environment is never light sampled.
float environmentPdf(vec3 dir)
{
    if (!(maxComponent(environment) > 0.0) || environmentBase < 0)
        return 0.0;
    return (1.0 - emissiveSelect) * envPdf(environmentParams(), dir);
}

struct LightSample
{
    vec3 direction;
    float distance;
    vec3 radiance;
    float pdf;
    bool delta;
    float offsetScale;
};

const int ALL_PUNCTUAL_LIGHTS = 8; // PathTraceScene::kAllPunctualLights

int punctualSampleCount()
{
    return lightCount <= ALL_PUNCTUAL_LIGHTS ? lightCount : 1;
}

void clearLightSample(out LightSample ls)
{
    ls.direction = vec3(0.0);
    ls.distance = 0.0;
    ls.radiance = vec3(0.0);
    ls.pdf = 0.0;
    ls.delta = false;
    ls.offsetScale = 0.0;
}

// PathTraceScene::samplePunctualLight.
bool samplePunctualLight(int k, float u, vec3 p, out LightSample ls)
{
    const float inf = uintBitsToFloat(0x7f800000u);
    clearLightSample(ls);
    float weight = 1.0;
    if (lightCount > ALL_PUNCTUAL_LIGHTS) {
        k = min(int(u * float(lightCount)), lightCount - 1);
        weight = float(lightCount);
    }
    if (k < 0 || k >= lightCount)
        return false;
    GpuLight l = lights[k];
    int type = int(l.positionType.w);
    vec3 color = l.colorIntensity.rgb;
    ls.delta = true;
    if (type == LIGHT_DIRECTIONAL) {
        ls.direction = -normalize(l.directionRange.xyz);
        ls.distance = inf;
        ls.radiance = color * weight;
        return true;
    }
    vec3 to = l.positionType.xyz - p;
    float d2 = dot(to, to);
    if (!(d2 > 1e-12))
        return false;
    float d = sqrt(d2);
    ls.direction = to / d;
    ls.distance = d;
    ls.offsetScale = maxComponent(abs(l.positionType.xyz));
    float atten = 1.0 / d2;
    if (l.directionRange.w > 0.0) {
        float r = d / l.directionRange.w;
        atten *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
    }
    if (type == LIGHT_SPOT) {
        float cd = dot(normalize(l.directionRange.xyz), -ls.direction);
        float t = clamp((cd - l.cone.x) * l.cone.y, 0.0, 1.0);
        atten *= t * t;
    }
    ls.radiance = color * atten * weight;
    return atten > 0.0;
}

// PathTraceScene::sampleAreaLight.
bool sampleAreaLight(vec3 p, vec3 u, out LightSample ls)
{
    const float inf = uintBitsToFloat(0x7f800000u);
    clearLightSample(ls);
    if (u.x < emissiveSelect) {
        float ue = min(u.x / emissiveSelect, 0.99999994);
        // lower_bound over the CDF: the first entry not below ue.
        int lo = 0, hi = emissiveCount;
        while (lo < hi) {
            int mid = (lo + hi) / 2;
            if (tables[mid] < ue)
                lo = mid + 1;
            else
                hi = mid;
        }
        int i = min(lo, emissiveCount - 1);
        EmissiveTriangle t = emissive[i];
        vec2 b = sampleTriangle(vec2(u.y, u.z));
        vec3 q = t.p0.xyz + b.x * t.e1.xyz + b.y * t.e2.xyz;
        ls.offsetScale = maxComponent(max(abs(t.p0.xyz), max(abs(t.p0.xyz + t.e1.xyz), abs(t.p0.xyz + t.e2.xyz))));
        vec3 to = q - p;
        float d2 = dot(to, to);
        if (!(d2 > 1e-12))
            return false;
        float d = sqrt(d2);
        ls.direction = to / d;
        ls.distance = d;
        float cosLight = -dot(ls.direction, t.normal.xyz);
        GpuMaterial m = materials[t.owner.z];
        if (cosLight <= 0.0 && m.doubleSided == 0)
            return false;
        ls.pdf = emissivePdf(t.owner.z, d, cosLight);
        if (!(ls.pdf > 0.0) || isinf(ls.pdf))
            return false;
        if (m.emissiveTexture < 0) {
            ls.radiance = m.emissive.rgb;
        } else {
            Surface s;
            interpolate(uint(t.owner.x), uint(t.owner.y), b.x, b.y, s, t.normal.xyz);
            ls.radiance = s.emission;
        }
        return true;
    }
    if (environmentBase >= 0) {
        ls.distance = inf;
        ls.pdf = (1.0 - emissiveSelect) * envSample(environmentParams(), vec2(u.y, u.z), ls.direction, ls.radiance);
        return ls.pdf > 0.0;
    }
    return false; // a constant environment: BSDF sampling only
}


#define MAX_TRANSPARENT_HITS 64

// Fraction of light that gets through along a shadow ray (CpuPathTracer::transmittance).
float transmittance(vec3 origin, vec3 direction, float tMax)
{
    if (hasAlpha == 0)
        return sceneTrace(origin, direction, 0.0, tMax, true).entry == BVH_NO_HIT ? 1.0 : 0.0;
    const float inf = uintBitsToFloat(0x7f800000u);
    float t = 1.0;
    for (int i = 0; i <= MAX_TRANSPARENT_HITS; ++i) {
        SceneHitInfo hit = sceneTrace(origin, direction, 0.0, tMax, false);
        if (hit.entry == BVH_NO_HIT)
            return t;
        int material;
        Surface s = surfaceAt(hit, origin, direction, material);
        t *= 1.0 - s.opacity;
        if (t <= 0.0)
            return 0.0;
        vec3 side = dot(direction, s.geometricNormal) > 0.0 ? s.geometricNormal : -s.geometricNormal;
        vec3 next = offsetRay(s.position, side, s.offsetScale);
        if (tMax != inf)
            tMax -= dot(next - origin, direction);
        origin = next;
        if (!(tMax > 0.0))
            return t;
    }
    return 0.0;
}

#endif
