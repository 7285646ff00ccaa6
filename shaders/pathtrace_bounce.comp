#version 450
// Wavefront path tracer, per bounce: each alive path of the input queue is intersected and
// shaded (CpuPathTracer::tracePixel's loop body: emission with MIS, next-event estimation with a
// shadow ray, BSDF sampling, Russian roulette); a path that goes on is appended to the output
// queue through its atomic counter (stream compaction), so the next bounce's indirect dispatch
// covers only live paths. Random numbers are the CPU's stratified samples, per (pixel, pass, bounce, pair, seed).
layout(local_size_x = 64) in;

#include "pathtrace_scene.glsl"
#include "pathtrace_state.glsl"

uniform int inHeader;   // word offset of the input queue's header
uniform int outHeader;  // of the output queue's
uniform int inQueue;    // word offset of the input queue
uniform int outQueue;   // of the output queue
uniform int pass;
uniform int seed;
uniform int maxBounces;
uniform int russianRouletteDepth;
uniform float clampIndirect;

// The stratified 2D sample `pair` of this pass at path vertex `vertex` (transparentVertex: the
// depth and the surfaces passed through at it, as CpuPathTracer).
vec2 vertexSample(uint pixel, uint vertex, uint pair)
{
    return stratified2D(uint(pass), sampleKey(pixel, vertex, pair, uint(seed)));
}

bool finite3(vec3 v) { return !any(isnan(v)) && !any(isinf(v)); }

// Stochastic transparency, straight on past a surface (not a bounce); false once a path has
// passed more than MAX_TRANSPARENT_HITS of them.
bool goThrough(inout int transparentHits, inout vec3 origin, vec3 throughOrigin)
{
    origin = throughOrigin;
    return ++transparentHits <= MAX_TRANSPARENT_HITS;
}

void contribute(inout vec3 L, vec3 c, bool indirect)
{
    if (!finite3(c))
        return;
    if (indirect && clampIndirect > 0.0) {
        float m = maxComponent(c);
        if (m > clampIndirect)
            c *= clampIndirect / m;
    }
    L += c;
}

void main()
{
    uint slot = gl_GlobalInvocationID.x;
    if (slot >= queues[inHeader + 3])
        return;
    uint pixel = queues[inQueue + slot];
    PathState st = paths[pixel];
    const float inf = uintBitsToFloat(0x7f800000u);
    vec3 origin = st.origin.xyz, direction = st.direction.xyz;
    vec3 throughput = st.throughput.xyz, L = st.radiance.xyz;
    float prevPdf = st.origin.w;
    bool prevDelta = st.direction.w != 0.0;
    int depth = int(st.throughput.w);
    int transparentHits = int(st.passed.x);
    Medium medium;
    medium.current = st.medium.rgb;
    medium.outer = st.outerMedium.rgb;
    bool alive = false;

    for (;;) {
#ifdef SCENE_TRAVERSAL_COUNT
        sceneNodesEntered = sceneTrianglesTested = 0u;
#endif
        SceneHitInfo hit = sceneTrace(origin, direction, 0.0, inf, false);
#ifdef SCENE_TRAVERSAL_COUNT
        // The heat AOV (GpuPathTracer runs this variant for the first bounce only): the camera
        // ray's closest-hit queries, through transparent surfaces too, summed in the film's w.
        if (depth == 0) {
            film[FILM_VEC4S * pixel].w += float(sceneNodesEntered);
            film[FILM_VEC4S * pixel + 2u].w += float(sceneTrianglesTested);
        }
#endif
        if (hit.entry == BVH_NO_HIT) {
            throughput *= mediumTransmittance(medium.current, inf);
            if (maxComponent(environment) > 0.0) {
                float w = prevDelta ? 1.0 : powerHeuristic(prevPdf, environmentPdf(direction));
                contribute(L, throughput * environmentRadiance(direction) * w, depth >= 2);
            }
            break;
        }
        throughput *= mediumTransmittance(medium.current, hit.t);
        int material;
        Surface s = surfaceAt(hit, origin, direction, material);
        uint vertex = transparentVertex(depth, transparentHits);
        // Partial coverage (alpha blend), as CpuPathTracer: the surface's emission and light
        // samples count by its opacity; the path goes on through it or off it by opacity.
        bool passThrough = s.opacity < 1.0 && vertexSample(pixel, vertex, PT_PAIR_OPACITY + uint(transparentHits)).x >= s.opacity;
        float coverage = clamp(s.opacity, 0.0, 1.0);
        vec3 throughOrigin = offsetRay(s.position, dot(direction, s.geometricNormal) > 0.0 ? s.geometricNormal : -s.geometricNormal, s.offsetScale);
        if (passThrough && coverage <= 0.0) {
            if (!goThrough(transparentHits, origin, throughOrigin))
                break;
            continue;
        }
        vec3 wo = -direction;
        bool front = dot(wo, s.geometricNormal) > 0.0;
        vec3 ng = front ? s.geometricNormal : -s.geometricNormal;
        vec3 ns = front ? s.shadingNormal : -s.shadingNormal;
        if (depth == 0 && !passThrough) {
            st.albedo = vec4(s.baseColor, hit.t);
            st.normal = vec4(ns, 0.0);
        }
        if (maxComponent(s.emission) > 0.0 && (front || s.doubleSided)) {
            float w = 1.0;
            if (!prevDelta)
                w = powerHeuristic(prevPdf, emissivePdf(material, hit.t, dot(wo, ng)));
            contribute(L, throughput * s.emission * (w * coverage), depth >= 2);
            if (depth == 0 && finite3(throughput * s.emission))
                st.emission.rgb += throughput * s.emission * coverage;
        }
        if (s.unlit || depth > maxBounces) {
            if (s.unlit) {
                contribute(L, throughput * s.baseColor * coverage, depth >= 2);
                if (depth == 0)
                    st.emission.rgb += throughput * s.baseColor * coverage;
            }
            if (passThrough && goThrough(transparentHits, origin, throughOrigin))
                continue;
            break;
        }

        float won = dot(wo, ns);
        if (won < 0.01)
            ns = normalize(ns + wo * (0.01 - won));
        vec3 tx, ty;
        orthonormalBasis(ns, tx, ty);
        BsdfInputs m;
        m.baseColor = s.baseColor;
        m.metallic = s.metallic;
        m.alpha = max(s.roughness * s.roughness, BSDF_MIN_ALPHA);
        m.eta = s.transmission > 0.0 && !front && !s.thinWalled ? 1.0 / s.ior : s.ior;
        m.specularColor = s.specularColor;
        m.specularWeight = s.specularWeight;
        m.transmission = s.transmission;
        m.thinWalled = s.thinWalled;
        vec3 woL = vec3(dot(wo, tx), dot(wo, ty), dot(wo, ns));

        // Next-event estimation: every punctual light (or one of many), then one area light.
        vec2 select = vertexSample(pixel, vertex, PT_PAIR_SELECT);
        vec2 lightPoint = vertexSample(pixel, vertex, PT_PAIR_LIGHT);
        float punctualU = lightCount > ALL_PUNCTUAL_LIGHTS ? vertexSample(pixel, vertex, PT_PAIR_PUNCTUAL).x : 0.0;
        LightSample ls;
        for (int k = 0, n = punctualSampleCount(); k <= n; ++k) {
            // k < n: punctual light k; k == n: the area light.
            bool found = k < n ? samplePunctualLight(k, punctualU, s.position, ls)
                               : sampleAreaLight(s.position, vec3(select.x, lightPoint), ls);
            if (!found)
                continue;
            vec3 wiL = vec3(dot(ls.direction, tx), dot(ls.direction, ty), dot(ls.direction, ns));
            float cosGeo = dot(ls.direction, ng);
            if ((wiL.z > 0.0) != (cosGeo > 0.0) || cosGeo == 0.0)
                continue;
            float bsdfPdf = 0.0;
            vec3 f = bsdfEval(m, woL, wiL, bsdfPdf);
            if (!(maxComponent(f) > 0.0))
                continue;
            vec3 c = throughput * f * (abs(wiL.z) * coverage) * ls.radiance;
            if (!ls.delta)
                c *= powerHeuristic(ls.pdf, bsdfPdf) / ls.pdf;
            vec3 so = offsetRay(s.position, cosGeo > 0.0 ? ng : -ng, s.offsetScale);
            vec3 sd = ls.direction;
            float tMax = inf;
            if (!isinf(ls.distance)) {
                // As CpuPathTracer: aimed from the moved origin at the light point, stopped
                // short of it by the light's own offset.
                vec3 target = s.position + ls.direction * ls.distance;
                vec3 toLight = target - so;
                float len = length(toLight);
                sd = toLight / len;
                tMax = len - distance(offsetRay(target, sd, ls.offsetScale), target);
            }
            float visible = tMax > 0.0 ? transmittance(so, sd, tMax) : 1.0;
            Medium across = mediumAfter(medium, cosGeo < 0.0, front, s.thinWalled, s.attenuation);
            if (visible > 0.0)
                contribute(L, c * visible * mediumTransmittance(across.current, tMax), depth >= 1);
        }

        if (passThrough) {
            if (!goThrough(transparentHits, origin, throughOrigin))
                break;
            continue;
        }

        // Continue by sampling the BSDF.
        vec3 wiL;
        float pdf = 0.0;
        vec2 bsdfU = vertexSample(pixel, vertex, PT_PAIR_BSDF);
        vec3 weight = bsdfSample(m, woL, vec3(select.y, bsdfU), wiL, pdf);
        if (!(pdf > 0.0) || !(maxComponent(weight) > 0.0) || !finite3(weight))
            break;
        vec3 wi = normalize(tx * wiL.x + ty * wiL.y + ns * wiL.z);
        float cosGeo = dot(wi, ng);
        if ((wiL.z > 0.0) != (cosGeo > 0.0) || cosGeo == 0.0)
            break;
        throughput *= weight;
        prevPdf = pdf;
        prevDelta = false;
        medium = mediumAfter(medium, cosGeo < 0.0, front, s.thinWalled, s.attenuation);
        origin = offsetRay(s.position, cosGeo > 0.0 ? ng : -ng, s.offsetScale);
        direction = wi;
        ++depth;
        if (russianRouletteDepth >= 0 && depth > russianRouletteDepth) {
            // sqrt, as the CPU backend (CpuPathTracer.cpp says why).
            float p = min(sqrt(maxComponent(throughput)), 0.95);
            if (vertexSample(pixel, uint(depth), PT_PAIR_ROULETTE).x >= p)
                break;
            throughput /= p;
        }
        alive = true;
        break;
    }

    st.origin = vec4(origin, prevPdf);
    st.direction = vec4(direction, prevDelta ? 1.0 : 0.0);
    st.throughput = vec4(throughput, float(depth));
    st.passed = vec4(float(transparentHits), 0.0, 0.0, 0.0);
    st.radiance = vec4(L, alive ? 0.0 : 1.0);
    st.medium = vec4(medium.current, 0.0);
    st.outerMedium = vec4(medium.outer, 0.0);
    paths[pixel] = st;
    if (alive) {
        uint at = atomicAdd(queues[outHeader + 3], 1u);
        queues[outQueue + at] = pixel;
    }
}
