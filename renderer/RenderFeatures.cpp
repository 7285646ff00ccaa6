#include "RenderFeatures.h"

#include "OitLayers.h"

#include <cstdio>

namespace lucent {

using State = RenderFeature::State;

namespace {
State onOff(bool on) { return on ? State::On : State::Off; }

std::string number(float v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", double(v));
    return buf;
}
} // namespace

std::vector<RenderFeature> RenderFeatures::effects(const RenderSettings& s, const GlCapabilities& caps)
{
    const char* tonemapper = s.tonemapper == Tonemapper::Agx ? "AgX" : "ACES (Narkowicz fit)";
    return {
        {"taa", onOff(s.taa), "16-offset Halton jitter, velocity reprojection, YCoCg variance clipping, compute"},
        {"upscaler", onOff(s.taa && s.renderScale < 1.0f),
         "Lucent's own temporal upscaler (not AMD FSR2) from render scale " + number(s.renderScale) + ", compute"},
        {"bloom", onOff(s.bloom), "half-size mip chain down (13-tap, thresholded) and up (tent), compute"},
        {"ssao", onOff(s.ssao), "16 depth-buffer samples within a world radius, 4x4 depth-aware blur, compute"},
        {"ssr", onOff(s.ssr),
         s.ssrHierarchical ? "hierarchical march through a nearest-depth pyramid; sky or VXGI specular where it misses, compute"
                           : "32-step linear depth march, 6 halvings; sky or VXGI specular where it misses, compute"},
        {"volumetric", onOff(s.volumetric), "24-step fog march lit by the sun, point and spot lights through their shadow maps and by the sky, compute"},
        {"atmosphere", onOff(s.atmosphere), "single-scattering sky (Rayleigh and Mie): the background, the ambient's sky, the path tracer's environment"},
        {"tonemap", State::On, std::string(tonemapper) + ", exposure " + number(s.exposure)},
        {"oit", onOff(s.oit),
         s.oit ? "order-independent transparency: " + std::to_string(OIT_LAYERS) +
                     " layers a pixel kept nearest first, the rest averaged behind them"
               : std::string("order-independent transparency (off: blended draws are sorted back to front per object)")},
        {"frustum culling", onOff(s.frustumCulling),
         s.multiDrawIndirect ? "per-primitive GPU cull, one multi-draw indirect per material and winding, compute"
                             : "per-primitive GPU cull, one indirect draw per primitive, compute"},
        {"hiz culling", onOff(s.frustumCulling && s.occlusionCulling),
         "two-phase Hi-Z occlusion culling: last frame's visible draws, then the rest against their depth pyramid"},
        {"vxgi", onOff(s.vxgi),
         caps.conservativeRaster ? "voxel cone tracing, conservative voxelization"
                                 : "voxel cone tracing, voxelized at voxel centres (no conservative raster)"},
        {"ray-traced shadows", onOff(s.rayTracedShadows), "shadow rays through the scene BVH, compute"},
    };
}

std::vector<RenderFeature> RenderFeatures::optionalPaths(const GlCapabilities& c)
{
    // A path a pass uses: active where the GL has it, else its fallback runs.
    auto used = [](const char* id, bool present, const char* active, const char* fallback) {
        return RenderFeature{id, present ? State::Active : State::Fallback, present ? active : fallback};
    };
    // An extension no pass uses yet: the GL may or may not have it; nothing depends on it.
    auto notBuilt = [](const char* id, bool present, const char* what) {
        return RenderFeature{id, present ? State::Unused : State::Absent, std::string("not built yet: ") + what};
    };
    return {
        used("GL_NV_conservative_raster", c.conservativeRaster, "VXGI voxelizes every triangle a voxel touches",
             "triangles voxelized where they cover a voxel centre; ones under a voxel can vanish"),
        used("GL_ARB_shader_viewport_layer_array", c.viewportLayerArray,
             "a point light's six shadow-cube faces in one instanced draw", "six draws per point light, one per face"),
        notBuilt("GL_NV_mesh_shader", c.meshShader, "meshlet path (the vertex pipeline draws everything)"),
        notBuilt("GL_NV_shading_rate_image", c.shadingRateImage, "variable rate shading (every pixel shaded)"),
        notBuilt("GL_ARB_bindless_texture", c.bindlessTexture, "bindless materials (textures bound per draw)"),
        used("GL_ARB_indirect_parameters", c.indirectParameters,
             "multi-draw indirect count: a batch the cull left empty is no work for the GPU",
             "each batch's commands drawn whole, the culled ones as instanceCount 0"),
        notBuilt("GL_KHR_shader_subgroup", c.shaderSubgroup, "subgroup operations in compute passes"),
        notBuilt("GL_ARB_texture_filter_anisotropic", c.anisotropicFilter, "anisotropic filtering of material textures"),
    };
}

std::string RenderFeatures::activeSummary(const GlCapabilities& caps)
{
    std::string out;
    for (const RenderFeature& f : optionalPaths(caps))
        if (f.state == State::Active)
            out += (out.empty() ? "" : ", ") + f.id;
    return out;
}

const char* RenderFeatures::stateName(State state)
{
    switch (state) {
    case State::On: return "on";
    case State::Off: return "off";
    case State::NotBuilt: return "not built";
    case State::Active: return "active";
    case State::Fallback: return "fallback";
    case State::Unused: return "unused";
    case State::Absent: return "absent";
    }
    return "?";
}

} // namespace lucent
