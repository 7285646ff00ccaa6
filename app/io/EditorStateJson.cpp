#include "EditorStateJson.h"

#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <cmath>

namespace lucent {

namespace {
using Object = tinygltf::Value::Object;

tinygltf::Value number(double v) { return tinygltf::Value(v); }

/// A finite number in [lo, hi] at `key`, else `fallback` (with a warning when present but bad).
double readNumber(const tinygltf::Value& o, const char* key, double lo, double hi, double fallback,
                  std::vector<std::string>* warnings)
{
    if (!o.IsObject() || !o.Has(key))
        return fallback;
    const tinygltf::Value& v = o.Get(key);
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : NAN;
    if (std::isfinite(d) && d >= lo && d <= hi)
        return d;
    warnings->push_back(std::string(EditorStateJson::kExtension) + "." + key + " is not a number in [" +
                        std::to_string(lo) + ", " + std::to_string(hi) + "]: ignored");
    return fallback;
}

bool readBool(const tinygltf::Value& o, const char* key, bool fallback)
{
    return o.IsObject() && o.Has(key) && o.Get(key).IsBool() ? o.Get(key).Get<bool>() : fallback;
}
} // namespace

tinygltf::Value EditorStateJson::write(const EditorState& state)
{
    Object root;
    if (state.view) {
        const RenderCamera& c = *state.view;
        tinygltf::Value::Array m;
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row)
                m.push_back(number(c.view[col][row]));
        Object view;
        view["matrix"] = tinygltf::Value(m);
        view["yfov"] = number(c.yfov);
        view["znear"] = number(c.znear);
        view["zfar"] = number(c.zfar);
        view["orthographic"] = tinygltf::Value(c.orthographic);
        view["ymag"] = number(c.ymag);
        root["view"] = tinygltf::Value(view);
    }
    Object render;
    render["exposure"] = number(state.render.exposure);
    render["shadows"] = tinygltf::Value(state.render.shadows);
    render["shadowMapSize"] = tinygltf::Value(state.render.shadowMapSize);
    render["highlightSelection"] = tinygltf::Value(state.render.highlightSelection);
    render["vxgi"] = tinygltf::Value(state.render.vxgi);
    render["rayTracedShadows"] = tinygltf::Value(state.render.rayTracedShadows);
    render["bloom"] = tinygltf::Value(state.render.bloom);
    render["bloomThreshold"] = number(state.render.bloomThreshold);
    render["bloomStrength"] = number(state.render.bloomStrength);
    render["coneTemporalFrames"] = tinygltf::Value(state.render.coneTemporalFrames);
    render["coneTraceScale"] = tinygltf::Value(state.render.coneTraceScale);
    render["ssao"] = tinygltf::Value(state.render.ssao);
    render["ssaoRadius"] = number(state.render.ssaoRadius);
    render["ssaoIntensity"] = number(state.render.ssaoIntensity);
    render["ssr"] = tinygltf::Value(state.render.ssr);
    render["ssrMaxDistance"] = number(state.render.ssrMaxDistance);
    render["ssrMaxRoughness"] = number(state.render.ssrMaxRoughness);
    render["atmosphere"] = tinygltf::Value(state.render.atmosphere);
    render["volumetric"] = tinygltf::Value(state.render.volumetric);
    render["fogDensity"] = number(state.render.fogDensity);
    render["fogAnisotropy"] = number(state.render.fogAnisotropy);
    render["oit"] = tinygltf::Value(state.render.oit);
    render["tonemapper"] = tinygltf::Value(std::string(state.render.tonemapper == Tonemapper::Agx ? "agx" : "aces"));
    render["frustumCulling"] = tinygltf::Value(state.render.frustumCulling);
    render["occlusionCulling"] = tinygltf::Value(state.render.occlusionCulling);
    render["ssrHierarchical"] = tinygltf::Value(state.render.ssrHierarchical);
    render["multiDrawIndirect"] = tinygltf::Value(state.render.multiDrawIndirect);
    render["taa"] = tinygltf::Value(state.render.taa);
    render["renderScale"] = number(state.render.renderScale);
    Object voxels;
    const VoxelGridSettings& g = state.render.voxels;
    voxels["resolution"] = tinygltf::Value(g.resolution);
    voxels["automaticBounds"] = tinygltf::Value(g.automaticBounds);
    voxels["min"] = tinygltf::Value(tinygltf::Value::Array{number(g.min.x), number(g.min.y), number(g.min.z)});
    voxels["max"] = tinygltf::Value(tinygltf::Value::Array{number(g.max.x), number(g.max.y), number(g.max.z)});
    voxels["anisotropic"] = tinygltf::Value(g.anisotropic);
    voxels["bounces"] = tinygltf::Value(g.bounces);
    voxels["followCamera"] = tinygltf::Value(g.followCamera);
    render["voxelGrid"] = tinygltf::Value(voxels);
    root["render"] = tinygltf::Value(render);
    root["animation"] = tinygltf::Value(state.animation);
    return tinygltf::Value(root);
}

EditorState EditorStateJson::read(const tinygltf::Value& value, std::vector<std::string>* warnings)
{
    EditorState state;
    if (!value.IsObject()) {
        warnings->push_back(std::string(kExtension) + " is not an object: ignored");
        return state;
    }
    if (value.Has("view")) {
        const tinygltf::Value& v = value.Get("view");
        const tinygltf::Value& m = v.IsObject() && v.Has("matrix") ? v.Get("matrix") : tinygltf::Value();
        bool ok = m.IsArray() && m.ArrayLen() == 16;
        RenderCamera c;
        for (int i = 0; ok && i < 16; ++i) {
            const double d = m.Get(i).IsNumber() ? m.Get(i).GetNumberAsDouble() : NAN;
            ok = std::isfinite(d) && std::abs(d) < 1e15;
            c.view[i / 4][i % 4] = float(d);
        }
        if (ok) {
            c.yfov = float(readNumber(v, "yfov", 1e-3, 3.1, c.yfov, warnings));
            c.znear = float(readNumber(v, "znear", 1e-6, 1e9, c.znear, warnings));
            c.zfar = float(readNumber(v, "zfar", 0.0, 1e12, c.zfar, warnings));
            c.orthographic = readBool(v, "orthographic", false);
            c.ymag = float(readNumber(v, "ymag", 1e-6, 1e9, c.ymag, warnings));
            state.view = c;
        } else {
            warnings->push_back(std::string(kExtension) + ".view has no valid 4x4 matrix: the scene is framed instead");
        }
    }
    if (value.Has("render")) {
        const tinygltf::Value& r = value.Get("render");
        RenderSettings& s = state.render;
        s.exposure = float(readNumber(r, "exposure", 1e-4, 1e4, s.exposure, warnings));
        s.shadows = readBool(r, "shadows", s.shadows);
        // Shadow maps are square powers of two the GPU can allocate.
        const int size = int(readNumber(r, "shadowMapSize", 256, 8192, s.shadowMapSize, warnings));
        if ((size & (size - 1)) == 0)
            s.shadowMapSize = size;
        else
            warnings->push_back(std::string(kExtension) + ".shadowMapSize is not a power of two: ignored");
        s.highlightSelection = readBool(r, "highlightSelection", s.highlightSelection);
        s.vxgi = readBool(r, "vxgi", s.vxgi);
        s.rayTracedShadows = readBool(r, "rayTracedShadows", s.rayTracedShadows);
        s.bloom = readBool(r, "bloom", s.bloom);
        s.bloomThreshold = float(readNumber(r, "bloomThreshold", 0.0, 1e4, s.bloomThreshold, warnings));
        s.bloomStrength = float(readNumber(r, "bloomStrength", 0.0, 100.0, s.bloomStrength, warnings));
        s.coneTemporalFrames =
            int(readNumber(r, "coneTemporalFrames", 1, RenderSettings::kMaxConeFrames, s.coneTemporalFrames, warnings));
        s.coneTraceScale = int(readNumber(r, "coneTraceScale", 1, 4, s.coneTraceScale, warnings));
        s.ssao = readBool(r, "ssao", s.ssao);
        s.ssaoRadius = float(readNumber(r, "ssaoRadius", 1e-3, 1e3, s.ssaoRadius, warnings));
        s.ssaoIntensity = float(readNumber(r, "ssaoIntensity", 0.0, 5.0, s.ssaoIntensity, warnings));
        s.ssr = readBool(r, "ssr", s.ssr);
        s.ssrMaxDistance = float(readNumber(r, "ssrMaxDistance", 1e-3, 1e6, s.ssrMaxDistance, warnings));
        s.ssrMaxRoughness = float(readNumber(r, "ssrMaxRoughness", 0.01, 1.0, s.ssrMaxRoughness, warnings));
        s.atmosphere = readBool(r, "atmosphere", s.atmosphere);
        s.volumetric = readBool(r, "volumetric", s.volumetric);
        s.fogDensity = float(readNumber(r, "fogDensity", 1e-6, 100.0, s.fogDensity, warnings));
        s.fogAnisotropy = float(readNumber(r, "fogAnisotropy", -0.95, 0.95, s.fogAnisotropy, warnings));
        s.oit = readBool(r, "oit", s.oit);
        if (r.Has("tonemapper")) {
            const tinygltf::Value& t = r.Get("tonemapper");
            const std::string name = t.IsString() ? t.Get<std::string>() : std::string();
            if (name == "aces" || name == "agx")
                s.tonemapper = name == "agx" ? Tonemapper::Agx : Tonemapper::Aces;
            else
                warnings->push_back(std::string(kExtension) + ".tonemapper is not \"aces\" or \"agx\": ignored");
        }
        s.frustumCulling = readBool(r, "frustumCulling", s.frustumCulling);
        s.occlusionCulling = readBool(r, "occlusionCulling", s.occlusionCulling);
        s.ssrHierarchical = readBool(r, "ssrHierarchical", s.ssrHierarchical);
        s.multiDrawIndirect = readBool(r, "multiDrawIndirect", s.multiDrawIndirect);
        s.taa = readBool(r, "taa", s.taa);
        s.renderScale =
            float(readNumber(r, "renderScale", RenderSettings::kMinRenderScale, 1.0, s.renderScale, warnings));
        if (r.Has("voxelGrid")) {
            const tinygltf::Value& v = r.Get("voxelGrid");
            VoxelGridSettings& g = s.voxels;
            g.resolution = int(readNumber(v, "resolution", VoxelGridSettings::kMinResolution,
                                          VoxelGridSettings::kMaxResolution, g.resolution, warnings));
            g.automaticBounds = readBool(v, "automaticBounds", g.automaticBounds);
            g.anisotropic = readBool(v, "anisotropic", g.anisotropic);
            g.followCamera = readBool(v, "followCamera", g.followCamera);
            g.bounces = int(readNumber(v, "bounces", 0, VoxelGridSettings::kMaxBounces, g.bounces, warnings));
            // Bounds: three finite numbers each, min below max on every axis, or the defaults.
            auto readPoint = [&](const char* key, glm::vec3* out) {
                const tinygltf::Value& a = v.Has(key) ? v.Get(key) : tinygltf::Value();
                if (!a.IsArray() || a.ArrayLen() != 3)
                    return false;
                for (int i = 0; i < 3; ++i) {
                    const double d = a.Get(i).IsNumber() ? a.Get(i).GetNumberAsDouble() : NAN;
                    if (!std::isfinite(d) || std::abs(d) > 1e9)
                        return false;
                    (*out)[i] = float(d);
                }
                return true;
            };
            glm::vec3 lo, hi;
            if (readPoint("min", &lo) && readPoint("max", &hi) && glm::all(glm::lessThan(lo, hi))) {
                g.min = lo;
                g.max = hi;
            } else if (v.Has("min") || v.Has("max")) {
                warnings->push_back(std::string(kExtension) + ".render.voxelGrid has no valid min/max: the default bounds are used");
                g.automaticBounds = true;
            }
        }
    }
    state.animation = int(readNumber(value, "animation", -1, 1e6, -1, warnings));
    return state;
}

} // namespace lucent
