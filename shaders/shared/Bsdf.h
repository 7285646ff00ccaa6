// glTF 2.0 metallic-roughness as a scattering function for the path tracer, shared by the CPU
// backend (C++) and GLSL. The layering follows the glTF specification's Appendix B:
//   dielectric = fresnel_mix(base = mix(lambert, rough refraction, transmission), layer = GGX)
//   metal      = GGX with Schlick Fresnel tinted by the base colour
//   material   = mix(dielectric, metal, metallic)
// with KHR_materials_specular's colour and weight in fresnel_mix and KHR_materials_ior's index.
// The microfacet lobes use GGX with Smith height-correlated masking-shadowing (Heitz 2014) and are
// sampled through the distribution of visible normals (Heitz 2018); refraction is Walter et al.
// 2007's rough dielectric in radiance form. Single scattering only: rough metal loses the energy
// of its inter-reflections between microfacets (test_path_tracer measures how much).
// A thin-walled surface (KHR_materials_transmission without a volume) transmits through both of
// its sides at once: the transmitted direction is the sampled reflection mirrored through the
// surface plane, spread by the roughness but not bent by the index of refraction, with 1 - F of
// the energy. An index-matched surface (eta 1) has no refraction half vector and uses the same lobe.
//
// Everything works in a local frame whose +z is the shading normal on the side of the outgoing
// direction wo (towards the camera); wi points towards the light. eta is the index of refraction
// on wi's side of a transmission over the one on wo's side (ior when entering, 1/ior when leaving;
// ior from either side of a thin-walled surface, whose two interfaces both go from air to ior).
#ifndef LUCENT_BSDF_H
#define LUCENT_BSDF_H
#include "Sampling.h"

SHARED_BEGIN

struct BsdfInputs
{
    vec3 baseColor;
    float metallic;
    float alpha;          // GGX width: perceptual roughness squared
    float eta;            // see above
    vec3 specularColor;   // KHR_materials_specular colour (white without the extension)
    float specularWeight; // KHR_materials_specular factor
    float transmission;   // KHR_materials_transmission factor
    bool thinWalled;      // no KHR_materials_volume (or thickness 0): transmission does not refract
};

/// The narrowest lobe the float arithmetic handles well; glossier surfaces are clamped to it.
#define BSDF_MIN_ALPHA 0.0016f

FN float ggxD(float cosH, float a2)
{
    float c2 = cosH * cosH;
    float d = c2 * (a2 - 1.0f) + 1.0f;
    return a2 / (PT_PI * d * d);
}

/// Smith's Lambda for GGX: G1 = 1 / (1 + Lambda).
FN float ggxLambda(float cosTheta, float a2)
{
    float c2 = max(cosTheta * cosTheta, 1e-12f);
    float tan2 = max(1.0f - c2, 0.0f) / c2;
    return 0.5f * (sqrt(1.0f + a2 * tan2) - 1.0f);
}

/// A microfacet normal drawn from the normals visible from wo (wo.z > 0), Heitz 2018.
FN vec3 ggxSampleVisibleNormal(vec3 wo, float alpha, vec2 u)
{
    vec3 vh = normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
    float lensq = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = lensq > 0.0f ? vec3(-vh.y, vh.x, 0.0f) * inversesqrt(lensq) : vec3(1.0f, 0.0f, 0.0f);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(u.x);
    float phi = 2.0f * PT_PI * u.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5f * (1.0f + vh.z);
    p2 = (1.0f - s) * sqrt(max(0.0f, 1.0f - p1 * p1)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(1e-6f, nh.z)));
}

/// The (1 - cos)^5 term of Schlick's approximation for light crossing into a medium eta times
/// denser; leaving a denser medium uses the transmitted angle, and total internal reflection gives 1.
FN float schlickWeight(float cosO, float eta)
{
    float c = cosO;
    if (eta < 1.0f) {
        float sin2t = (1.0f - cosO * cosO) / (eta * eta);
        if (sin2t >= 1.0f)
            return 1.0f;
        c = sqrt(1.0f - sin2t);
    }
    float m = clamp(1.0f - c, 0.0f, 1.0f);
    float m2 = m * m;
    return m2 * m2 * m;
}

/// KHR_materials_specular's dielectric reflectance at normal incidence.
FN vec3 dielectricF0(BsdfInputs m)
{
    float r = (m.eta - 1.0f) / (m.eta + 1.0f);
    return min(vec3(r * r) * m.specularColor, vec3(1.0f));
}

/// How likely sample() picks the specular reflection, diffuse and refraction lobes (they sum to 1):
/// each lobe's share of the energy, estimated from wo alone so eval() can recompute them.
FN vec3 bsdfLobeProbabilities(BsdfInputs m, vec3 wo)
{
    float w = schlickWeight(wo.z, m.eta);
    vec3 f0 = dielectricF0(m);
    // Capped below 1: beyond the critical angle of the mean surface some microfacets still
    // refract, and the refraction lobe must keep a chance to sample them.
    float fo = min(m.specularWeight * maxComponent(f0 + (vec3(1.0f) - f0) * w), 0.9f);
    float metalF = luminance(m.baseColor + (vec3(1.0f) - m.baseColor) * w);
    float albedo = luminance(m.baseColor);
    float pSpec = (1.0f - m.metallic) * fo + m.metallic * metalF;
    float pDiff = (1.0f - m.metallic) * (1.0f - fo) * (1.0f - m.transmission) * albedo;
    float pTrans = (1.0f - m.metallic) * (1.0f - fo) * m.transmission * albedo;
    float total = pSpec + pDiff + pTrans;
    if (total <= 0.0f)
        return vec3(1.0f, 0.0f, 0.0f);
    return vec3(pSpec, pDiff, pTrans) / total;
}

/// The BSDF value f(wo, wi) (without the cosine) and the pdf with which bsdfSample() returns wi.
FN vec3 bsdfEval(BsdfInputs m, vec3 wo, vec3 wi, OUT(float) pdf)
{
    pdf = 0.0f;
    if (wo.z <= 0.0f || wi.z == 0.0f)
        return vec3(0.0f);
    vec3 probs = bsdfLobeProbabilities(m, wo);
    float a2 = m.alpha * m.alpha;
    float lambdaO = ggxLambda(wo.z, a2);
    vec3 f0 = dielectricF0(m);
    if (wi.z > 0.0f) {
        vec3 h = normalize(wo + wi);
        float oh = max(dot(wo, h), 0.0f);
        float d = ggxD(h.z, a2);
        float g2 = 1.0f / (1.0f + lambdaO + ggxLambda(wi.z, a2));
        float spec = d * g2 / (4.0f * wo.z * wi.z);
        vec3 fr = f0 + (vec3(1.0f) - f0) * schlickWeight(oh, m.eta);
        float m5 = pow(1.0f - oh, 5.0f);
        vec3 fMetal = m.baseColor + (vec3(1.0f) - m.baseColor) * m5;
        float baseWeight = 1.0f - m.specularWeight * maxComponent(fr);
        vec3 dielectric = m.specularWeight * fr * spec + baseWeight * (1.0f - m.transmission) * m.baseColor * PT_INV_PI;
        pdf = probs.x * d / (4.0f * wo.z * (1.0f + lambdaO)) + probs.y * wi.z * PT_INV_PI;
        return (1.0f - m.metallic) * dielectric + m.metallic * fMetal * spec;
    }
    if (m.transmission <= 0.0f || m.metallic >= 1.0f)
        return vec3(0.0f);
    if (m.thinWalled || abs(m.eta - 1.0f) < 1e-4f) {
        // The reflection lobe at wi mirrored back above the surface: same half vector, Fresnel
        // and masking, so reflection and transmission share the energy by F and 1 - F.
        vec3 wr = vec3(wi.x, wi.y, -wi.z);
        vec3 h = normalize(wo + wr);
        float oh = max(dot(wo, h), 0.0f);
        float d = ggxD(h.z, a2);
        float g2 = 1.0f / (1.0f + lambdaO + ggxLambda(wr.z, a2));
        float spec = d * g2 / (4.0f * wo.z * wr.z);
        vec3 fr = f0 + (vec3(1.0f) - f0) * schlickWeight(oh, m.eta);
        float baseWeight = 1.0f - m.specularWeight * maxComponent(fr);
        pdf = probs.z * d / (4.0f * wo.z * (1.0f + lambdaO));
        return (1.0f - m.metallic) * m.transmission * baseWeight * m.baseColor * spec;
    }
    // Generalised half vector of a refraction, turned to the +z side.
    vec3 h = normalize(wo + m.eta * wi);
    if (h.z < 0.0f)
        h = -h;
    float oh = dot(wo, h);
    float ih = dot(wi, h);
    if (oh <= 0.0f || ih >= 0.0f)
        return vec3(0.0f);
    float d = ggxD(h.z, a2);
    float g2 = 1.0f / (1.0f + lambdaO + ggxLambda(wi.z, a2));
    float denom = oh + m.eta * ih;
    denom = denom * denom;
    float bt = d * g2 * oh * abs(ih) / (wo.z * abs(wi.z) * denom);
    vec3 fr = f0 + (vec3(1.0f) - f0) * schlickWeight(oh, m.eta);
    float baseWeight = 1.0f - m.specularWeight * maxComponent(fr);
    float pdfH = d * oh / (wo.z * (1.0f + lambdaO));
    pdf = probs.z * pdfH * m.eta * m.eta * abs(ih) / denom;
    return (1.0f - m.metallic) * m.transmission * baseWeight * m.baseColor * bt;
}

/// Draws wi for wo from three uniform numbers (lobe choice, then the direction). Returns
/// f * |cos| / pdf with the full (all lobes) f and pdf, or zero with pdf 0 when the draw leaves the
/// lobe's domain (below the surface, total internal reflection).
FN vec3 bsdfSample(BsdfInputs m, vec3 wo, vec3 u, OUT(vec3) wi, OUT(float) pdf)
{
    pdf = 0.0f;
    wi = vec3(0.0f, 0.0f, 1.0f);
    if (wo.z <= 0.0f)
        return vec3(0.0f);
    vec3 probs = bsdfLobeProbabilities(m, wo);
    vec2 uv = vec2(u.y, u.z);
    if (u.x < probs.x) {
        vec3 h = ggxSampleVisibleNormal(wo, m.alpha, uv);
        wi = 2.0f * dot(wo, h) * h - wo;
        if (wi.z <= 0.0f)
            return vec3(0.0f);
    } else if (u.x < probs.x + probs.y) {
        wi = sampleCosineHemisphere(uv);
        if (wi.z <= 0.0f)
            return vec3(0.0f);
    } else if (m.thinWalled || abs(m.eta - 1.0f) < 1e-4f) {
        // A reflection, mirrored through the surface plane (see bsdfEval).
        vec3 h = ggxSampleVisibleNormal(wo, m.alpha, uv);
        wi = 2.0f * dot(wo, h) * h - wo;
        if (wi.z <= 0.0f)
            return vec3(0.0f);
        wi.z = -wi.z;
    } else {
        vec3 h = ggxSampleVisibleNormal(wo, m.alpha, uv);
        float cosO = dot(wo, h);
        float sin2t = (1.0f - cosO * cosO) / (m.eta * m.eta);
        if (cosO <= 0.0f || sin2t >= 1.0f)
            return vec3(0.0f);
        float cosT = sqrt(1.0f - sin2t);
        wi = -wo / m.eta + (cosO / m.eta - cosT) * h;
        wi = normalize(wi);
        if (wi.z >= 0.0f)
            return vec3(0.0f);
    }
    vec3 f = bsdfEval(m, wo, wi, pdf);
    if (pdf <= 0.0f)
        return vec3(0.0f);
    return f * abs(wi.z) / pdf;
}

SHARED_END
#endif
