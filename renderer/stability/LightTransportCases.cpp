// Cases where a method's light transport fails: VXGI's leaking and over-occluding voxels, the
// path tracer's fireflies, the raster path's blindness to emissive surfaces.
#include "StabilityCases.h"

#include "GlCapabilities.h"
#include "scene/RenderSceneShapes.h"

#include <cmath>

namespace lucent::stability {

namespace {

/// A lamp (an emitting square) beside a wall, a floor on each side of it; no sky, no other light.
/// `fence`: the wall is 256 vertical slats covering 30% of it, a quarter of a voxel apart at grid 64.
RenderScene wallScene(bool fence)
{
    RenderScene s = shapes::emptyScene();
    s.materials.push_back(shapes::emitter(glm::vec3(10.0f)));
    s.materials.push_back(shapes::lambert(glm::vec3(0.8f)));
    if (!fence) {
        shapes::addSquare(s, glm::vec3(0.0f), glm::vec3(1, 0, 0), 1.2f, 1);
    } else {
        constexpr int kSlats = 256;
        const float pitch = 2.4f / kSlats;
        for (int i = 0; i < kSlats; ++i) {
            const float z0 = -1.2f + pitch * float(i), z1 = z0 + 0.3f * pitch;
            shapes::addQuad(s, {0, -1.2f, z1}, {0, -1.2f, z0}, {0, 1.2f, z0}, {0, 1.2f, z1}, 1);
        }
    }
    shapes::addSquare(s, glm::vec3(-0.6f, 0.0f, 0.0f), glm::vec3(1, 0, 0), 0.3f, 0);   // the lamp, facing the wall
    shapes::addSquare(s, glm::vec3(-0.5f, -0.9f, 0.0f), glm::vec3(0, 1, 0), 0.45f, 1); // the lit floor
    shapes::addSquare(s, glm::vec3(0.5f, -0.9f, 0.0f), glm::vec3(0, 1, 0), 0.45f, 1);  // the floor beyond
    return s;
}

/// Looking straight down at the floor whose centre is at x.
RenderCamera floorView(float x) { return shapes::lookAt({x, 0.0f, 0.0f}, {x, -0.9f, 0.0f}, {0, 0, -1}, 0.5f); }

/// The floor beyond the wall's brightness over the lit floor's, by one method.
double beyondOverLit(MethodRenderer& r, const RenderScene& s, const MethodSpec& m)
{
    const double lit = renderAt(r, s, floorView(-0.5f), m).meanLuminance();
    const double beyond = renderAt(r, s, floorView(0.5f), m).meanLuminance();
    return lit > 0.0 ? beyond / lit : 0.0;
}

} // namespace

StabilityCaseResult thinWallLeak(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "thin-wall-leak";
    c.title = "Zero-thickness wall: light leaking";
    c.scene = "An emitting square lights a floor beside a single-sided, zero-thickness wall; a second floor lies "
              "beyond the wall, where no light can reach. No sky, no other light.";
    c.quantities = {{"leak", "the floor beyond the wall's mean brightness over the lit floor's (truth: 0)"}};
    const RenderScene s = wallScene(false);
    const double iso = beyondOverLit(r, s, MethodSpec::vxgi(64, false));
    const double aniso = beyondOverLit(r, s, MethodSpec::vxgi(64));
    const double aniso128 = beyondOverLit(r, s, MethodSpec::vxgi(128));
    const double pt = beyondOverLit(r, s, MethodSpec::pathTrace(64));
    c.add("vxgi 64 isotropic", "leak", iso);
    c.add("vxgi 64", "leak", aniso);
    c.add("vxgi 128", "leak", aniso128);
    c.add("pt 64 spp", "leak", pt);
    c.finding = format("VXGI with one averaged mip chain leaks %.1f%% of the lit floor's light through the wall: a "
                       "wall one voxel thick is half transparent at the next mip level, and cones read it there. "
                       "Lucent's default, six directional mip chains, leaks %.2f%% at grid 64 and %.2f%% at grid 128. "
                       "The path tracer leaks nothing (%.1g).",
                       100.0 * iso, 100.0 * aniso, 100.0 * aniso128, pt);
    return c;
}

StabilityCaseResult subVoxelFence(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "sub-voxel-fence";
    c.title = "Geometry thinner than a voxel: over-occlusion";
    c.scene = "The same lamp and floors, with the wall replaced by a fence of 256 slats that cover 30% of it, a "
              "quarter of a grid-64 voxel apart: 70% of the light gets through.";
    c.quantities = {{"transmission",
                     "the method's (far floor over lit floor) over the converged path tracer's (truth: 1)"}};
    const RenderScene s = wallScene(true);
    MethodSpec ref = MethodSpec::pathTrace(256);
    ref.seed = 0x9e3779b9u;
    const double truth = beyondOverLit(r, s, ref);
    auto transmission = [&](const MethodSpec& m) { return truth > 0.0 ? beyondOverLit(r, s, m) / truth : 0.0; };
    const double v64 = transmission(MethodSpec::vxgi(64)), v256 = transmission(MethodSpec::vxgi(256));
    const double iso = transmission(MethodSpec::vxgi(64, false));
    const double pt = transmission(MethodSpec::pathTrace(64));
    c.add("vxgi 64", "transmission", v64);
    c.add("vxgi 64 isotropic", "transmission", iso);
    c.add("vxgi 256", "transmission", v256);
    c.add("pt 64 spp", "transmission", pt);
    c.finding = format("The path tracer lets %.0f%% of the true light through the fence. VXGI lets %.1f%% through at grid "
                       "64 and %.1f%% at grid 256 (%.1f%% at 64 with averaged mips). A voxel is solid or empty, so no "
                       "grid can hold a surface that is 30%% covered: at grid 256 the slats are one voxel apart, every "
                       "voxel column holds one and the fence is a wall; at grid 64 they are a quarter of a voxel "
                       "apart and, without conservative rasterization, only those that cover a voxel's centre are "
                       "voxelized, so the wall has holes where the fence happens to miss the centres. A fence, a "
                       "grille or foliage finer than a voxel darkens what lies behind it, and a finer grid does not "
                       "help until the gaps are wider than a voxel.",
                       100.0 * pt, 100.0 * v64, 100.0 * v256, 100.0 * iso);
    return c;
}

StabilityCaseResult tinyBrightLight(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "tiny-bright-light";
    c.title = "A tiny, very bright light: fireflies";
    c.scene = "A closed grey room lit only by an emitting sphere 1 cm across (radiance 1000), above a mirror-like "
              "metal ball (roughness 0.05). Paths that bounce off a wall into the ball and on to the light are "
              "rare and carry a huge weight: fireflies.";
    c.quantities = {{"fireflies", "pixels brighter than 4 times the converged image's (plus 0.05), as a fraction"},
                    {"firefly share", "the part of the relative MSE that those pixels make"},
                    {"relmse", "relative MSE against the converged path tracer (1024 spp)"},
                    {"bias", "mean brightness over the converged image's, minus 1"}};
    RenderScene s = shapes::emptyScene();
    s.materials.push_back(shapes::lambert(glm::vec3(0.7f)));
    s.materials.push_back(shapes::plainMaterial(glm::vec3(0.95f), 1.0f, 0.05f));
    s.materials.push_back(shapes::emitter(glm::vec3(1000.0f)));
    shapes::addBox(s, glm::vec3(-1.0f), glm::vec3(1.0f), 0, true);
    shapes::addSphere(s, {0.0f, -0.6f, 0.0f}, 0.4f, 1, 32, 64);
    shapes::addSphere(s, {0.0f, 0.8f, 0.0f}, 0.01f, 2, 8, 16);
    const RenderCamera camera = shapes::lookAt({0.0f, 0.0f, 0.95f}, {0.0f, -0.4f, 0.0f}, {0, 1, 0}, 1.0f);
    const MethodImage truth = reference(r, s, camera, 1024);
    const double truthMean = truth.meanLuminance();
    struct Errors
    {
        double fireflies = 0.0, share = 0.0, relmse = 0.0, bias = 0.0;
    };
    auto measure = [&](const MethodSpec& m) {
        const MethodImage im = renderAt(r, s, camera, m);
        Errors e;
        double total = 0.0, inFireflies = 0.0;
        int n = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                const float* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
                const float* q = &truth.rgb[(std::size_t(y) * im.width + x) * 3];
                double err = 0.0;
                for (int k = 0; k < 3; ++k)
                    err += (double(p[k]) - q[k]) * (double(p[k]) - q[k]) / (double(q[k]) * q[k] + 0.01);
                total += err;
                if (im.luminance(x, y) > 4.0 * truth.luminance(x, y) + 0.05) {
                    ++n;
                    inFireflies += err;
                }
            }
        e.fireflies = double(n) / double(im.width * im.height);
        e.share = total > 0.0 ? inFireflies / total : 0.0;
        e.relmse = relMse(im, truth);
        e.bias = truthMean > 0.0 ? im.meanLuminance() / truthMean - 1.0 : 0.0;
        return e;
    };
    MethodSpec clamped = MethodSpec::pathTrace(16);
    clamped.clampIndirect = 4.0f;
    const Errors pt16 = measure(MethodSpec::pathTrace(16)), pt256 = measure(MethodSpec::pathTrace(256));
    const Errors cl = measure(clamped), dn = measure(MethodSpec::denoised(16)), vx = measure(MethodSpec::vxgi(64));
    c.add("pt 16 spp", "fireflies", pt16.fireflies);
    c.add("pt 16 spp", "firefly share", pt16.share);
    c.add("pt 16 spp", "relmse", pt16.relmse);
    c.add("pt 256 spp", "relmse", pt256.relmse);
    c.add(clamped.label(), "relmse", cl.relmse);
    c.add(clamped.label(), "bias", cl.bias);
    c.add("pt 16 spp denoised", "relmse", dn.relmse);
    // Conservative rasterization (GL_NV_conservative_raster) voxelizes every triangle a voxel
    // touches; the fallback (llvmpipe, CI) only those that cover a voxel's centre.
    const bool conservative = GlCapabilities::probe().conservativeRaster;
    c.add(conservative ? "vxgi 64 conservative" : "vxgi 64", "bias", vx.bias);
    c.finding = format(
        "At 16 spp %.2f%% of the pixels are fireflies, and they make %.0f%% of the relative MSE (%.3g). At 256 spp "
        "%.2f%% still are (%.0f%% of %.3g): more samples shrink fireflies slowly. Clamping each indirect sample's "
        "luminance at 4 (`PathTraceSettings::clampIndirect`) gives relative MSE %.3g at 16 spp, at the price of a "
        "biased image: %+.1f%% in mean brightness. The denoiser at 16 spp gives %.3g. VXGI has no noise; here it is "
        "%+.0f%% in mean brightness. %s",
        100.0 * pt16.fireflies, 100.0 * pt16.share, pt16.relmse, 100.0 * pt256.fireflies, 100.0 * pt256.share,
        pt256.relmse, cl.relmse, 100.0 * cl.bias, dn.relmse, 100.0 * vx.bias,
        conservative ? "This GL has conservative rasterization, so the 1 cm sphere, smaller than a voxel (3 cm at "
                       "grid 64), still emits from the voxels it touches."
                     : "This GL has no conservative rasterization (GL_NV_conservative_raster): the 1 cm sphere's "
                       "triangles, smaller than a voxel (3 cm at grid 64), cover no voxel's centre when they are "
                       "voxelized, so no voxel emits and the light is lost.");
    return c;
}

StabilityCaseResult emissiveOnly(MethodRenderer& r)
{
    StabilityCaseResult c;
    c.id = "emissive-only";
    c.title = "Lit only by an emitting surface";
    c.scene = "A closed grey room with a box in it, lit only by an emitting panel on the ceiling: no lights, no "
              "sky.";
    c.quantities = {{"bias", "mean brightness over the converged path tracer's (1024 spp), minus 1"},
                    {"relmse", "relative MSE against the same"}};
    RenderScene s = shapes::emptyScene();
    s.materials.push_back(shapes::lambert(glm::vec3(0.7f)));
    s.materials.push_back(shapes::emitter(glm::vec3(8.0f)));
    s.materials.push_back(shapes::lambert(glm::vec3(0.5f)));
    shapes::addBox(s, glm::vec3(-1.0f), glm::vec3(1.0f), 0, true);
    shapes::addSquare(s, {0.0f, 0.98f, 0.0f}, {0, -1, 0}, 0.3f, 1);
    shapes::addBox(s, {-0.3f, -1.0f, -0.3f}, {0.3f, -0.4f, 0.3f}, 2, false);
    const RenderCamera camera = shapes::lookAt({0.0f, 0.0f, 0.95f}, {0.0f, -0.3f, 0.0f}, {0, 1, 0}, 1.2f);
    const MethodImage truth = reference(r, s, camera, 1024);
    const double truthMean = truth.meanLuminance();
    double bias[5], rel[5];
    const MethodSpec methods[5] = {MethodSpec::raster(), MethodSpec::vxgi(64), MethodSpec::vxgi(128),
                                   MethodSpec::pathTrace(16), MethodSpec::denoised(16)};
    for (int i = 0; i < 5; ++i) {
        const MethodImage im = renderAt(r, s, camera, methods[i]);
        bias[i] = im.meanLuminance() / truthMean - 1.0;
        rel[i] = relMse(im, truth);
    }
    c.add("raster", "bias", bias[0]);
    for (int i = 1; i < 5; ++i) {
        c.add(methods[i].label(), "bias", bias[i]);
        c.add(methods[i].label(), "relmse", rel[i]);
    }
    c.finding = format(
        "The raster path lights nothing by an emitting surface: the room is black but for the panel (%+.0f%% in "
        "mean brightness). VXGI picks the panel up in its voxels and lights the room by it: %+.1f%% at grid 64, "
        "%+.1f%% at grid 128 (relative MSE %.3g, %.3g). The path tracer samples the panel as a light: %+.1f%% at "
        "16 spp (relative MSE %.3g, %.3g denoised). Turn on Global Illumination for scenes lit this way.",
        100.0 * bias[0], 100.0 * bias[1], 100.0 * bias[2], rel[1], rel[2], 100.0 * bias[3], rel[3], rel[4]);
    return c;
}

} // namespace lucent::stability
