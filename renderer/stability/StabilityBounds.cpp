// The stability suite's bounds: what each measure must keep. The numbers were recorded on Mesa
// llvmpipe (LLVM 15, the CI machine's GL) on 2026-12-15 with `lucent bench stability --json`;
// a regression bound is the recorded value with room for a rounding change (about 1.5x, or a
// small absolute floor where the value is near 0), a failure bound is the failure the case was
// made to show. Change a bound only with the measurement that justifies it.
#include "StabilityCase.h"

#include <cstdio>

namespace lucent {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string measured(double v)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "measured %.3g", v);
    return buf;
}

} // namespace

const std::vector<StabilityBound>& stabilityBounds()
{
    static const std::vector<StabilityBound> bounds = [] {
        std::vector<StabilityBound> b;
        auto upTo = [&](const char* id, const std::string& method, const char* q, double hi, std::string why) {
            b.push_back({id, method, q, -kInf, hi, std::move(why)});
        };
        auto atLeast = [&](const char* id, const std::string& method, const char* q, double lo, std::string why) {
            b.push_back({id, method, q, lo, kInf, std::move(why)});
        };
        auto within = [&](const char* id, const std::string& method, const char* q, double lo, double hi, std::string why) {
            b.push_back({id, method, q, lo, hi, std::move(why)});
        };
        const char* noNan = "a NaN must never reach the image";
        const std::vector<std::string> geometryMethods = {"raster", "vxgi 64", "pt 16 spp", "pt gpu 16 spp"};

        atLeast("thin-wall-leak", "vxgi 64 isotropic", "leak", 0.05, "the failure the case exists for (measured 0.18)");
        upTo("thin-wall-leak", "vxgi 64", "leak", 0.03, measured(0.0202));
        upTo("thin-wall-leak", "vxgi 128", "leak", 0.015, measured(0.0088));
        upTo("thin-wall-leak", "pt 64 spp", "leak", 1e-4, "no path reaches the far floor (measured 0)");

        within("sub-voxel-fence", "vxgi 64", "transmission", 0.25, 0.6,
               "the failure the case exists for: a slat fills its voxel (measured 0.431)");
        within("sub-voxel-fence", "vxgi 64 isotropic", "transmission", 0.2, 0.6, measured(0.393));
        within("sub-voxel-fence", "vxgi 256", "transmission", 0.04, 0.3, measured(0.081));
        within("sub-voxel-fence", "pt 64 spp", "transmission", 0.95, 1.05, "unbiased: 1 within its noise (measured 1.000)");

        atLeast("tiny-bright-light", "pt 16 spp", "fireflies", 2.0 / 4096.0,
                "the failure the case exists for: at least 2 pixels (measured 3)");
        atLeast("tiny-bright-light", "pt 16 spp", "firefly share", 0.5, "the failure the case exists for (measured 0.958)");
        upTo("tiny-bright-light", "pt 16 spp", "relmse", 3.6, measured(2.39));
        upTo("tiny-bright-light", "pt 256 spp", "relmse", 0.4, measured(0.263));
        upTo("tiny-bright-light", "pt 16 spp clamp 4", "relmse", 0.16, measured(0.106));
        within("tiny-bright-light", "pt 16 spp clamp 4", "bias", -0.07, 0.0, "the clamp's price: darker (measured -0.021)");
        upTo("tiny-bright-light", "pt 16 spp denoised", "relmse", 0.02, measured(0.0127));
        upTo("tiny-bright-light", "vxgi 64", "bias", -0.9,
             "the failure without conservative rasterization: a light smaller than a voxel is lost (measured -1)");
        atLeast("tiny-bright-light", "vxgi 64 conservative", "bias", -0.9,
                "conservative voxelization keeps a light smaller than a voxel");

        upTo("emissive-only", "raster", "bias", -0.5, "the failure the case exists for: no light but the panel (measured -1)");
        within("emissive-only", "vxgi 64", "bias", -0.56, -0.36, measured(-0.462));
        upTo("emissive-only", "vxgi 64", "relmse", 0.45, measured(0.297));
        within("emissive-only", "vxgi 128", "bias", -0.5, -0.3, measured(-0.405));
        upTo("emissive-only", "vxgi 128", "relmse", 0.4, measured(0.268));
        within("emissive-only", "pt 16 spp", "bias", -0.03, 0.03, "unbiased: 0 within its noise (measured 0.003)");
        upTo("emissive-only", "pt 16 spp", "relmse", 0.06, measured(0.0383));
        within("emissive-only", "pt 16 spp denoised", "bias", -0.04, 0.03, measured(-0.0252));
        upTo("emissive-only", "pt 16 spp denoised", "relmse", 0.004, measured(0.0025));

        for (const std::string& m : geometryMethods) {
            upTo("degenerate-triangles", m, "cracks", 0.002, "measured 0.00024 (1 pixel) or less");
            upTo("degenerate-triangles", m, "non-finite", 0.0, noNan);
        }

        // Camera-relative lighting and shadow lookups took these from 0.00608 / 0.149 / 0.323
        // (acne 0.051) for raster and 0.00558 / 0.128 / 0.311 (0.0518) for VXGI.
        upTo("far-from-origin", "raster", "relmse 1e3", 5e-4, measured(0.000141));
        upTo("far-from-origin", "raster", "relmse 1e4", 0.004, measured(0.00222));
        upTo("far-from-origin", "raster", "relmse 1e5", 0.025, measured(0.0167));
        upTo("far-from-origin", "raster", "acne 1e5", 0.004, measured(0.00122));
        upTo("far-from-origin", "vxgi 64", "relmse 1e3", 5e-4, measured(9.9e-5));
        upTo("far-from-origin", "vxgi 64", "relmse 1e4", 0.009, measured(0.00593));
        upTo("far-from-origin", "vxgi 64", "relmse 1e5", 0.032, measured(0.0212));
        upTo("far-from-origin", "vxgi 64", "acne 1e5", 0.005, measured(0.0022));
        for (const char* m : {"pt 16 spp", "pt gpu 16 spp"}) {
            upTo("far-from-origin", m, "relmse 1e3", 1e-3, measured(4.63e-5));
            upTo("far-from-origin", m, "relmse 1e4", 0.002, measured(0.00108));
            upTo("far-from-origin", m, "relmse 1e5", 0.125, measured(0.0824));
            upTo("far-from-origin", m, "acne 1e5", 0.031, measured(0.0205));
        }

        upTo("coplanar-faces", "raster", "speckle", 0.4, measured(0.267));
        upTo("coplanar-faces", "vxgi 64", "speckle", 0.4, measured(0.267));
        upTo("coplanar-faces", "pt 16 spp", "speckle", 0.04, measured(0.0161));
        upTo("coplanar-faces", "pt gpu 16 spp", "speckle", 0.04, measured(0.0171));
        for (const std::string& m : geometryMethods) {
            upTo("coplanar-faces", m + ", lifted 1 mm", "speckle", 0.01, "the mitigation must remove it (measured 0)");
            atLeast("coplanar-faces", m + ", lifted 1 mm", "green", 0.99, "the lifted face must win everywhere (measured 1)");
        }

        for (const char* m : {"raster", "vxgi 64", "pt 16 spp", "pt gpu 16 spp", "pt 16 spp denoised"})
            upTo("nan-inputs", m, "non-finite", 0.0, noNan);
        upTo("nan-inputs", "raster", "damaged", 0.02, measured(0.0095));
        for (const char* m : {"vxgi 64", "pt 16 spp", "pt gpu 16 spp", "pt 16 spp denoised"})
            upTo("nan-inputs", m, "damaged", 0.01, "measured 0.0027 or less");

        for (const char* m : {"raster", "vxgi 64", "pt 4 spp", "pt gpu 4 spp", "pt 4 spp denoised"}) {
            upTo("empty-scene", m, "non-finite", 0.0, noNan);
            upTo("empty-scene", m, "relmse", 1e-5, "the sky alone: measured 8.2e-08 or less");
        }

        for (const std::string& m : geometryMethods)
            upTo("camera-inside-geometry", m, "non-finite", 0.0, noNan);
        within("camera-inside-geometry", "raster", "brightness", 0.15, 0.4, "back faces culled: sees out (measured 0.264)");
        within("camera-inside-geometry", "vxgi 64", "brightness", 0.15, 0.4, "back faces culled: sees out (measured 0.267)");
        upTo("camera-inside-geometry", "pt 16 spp", "brightness", 1e-3, "no light gets into a closed box (measured 0)");
        upTo("camera-inside-geometry", "pt gpu 16 spp", "brightness", 1e-3, "no light gets into a closed box (measured 0)");

        atLeast("inverted-hull-outline", "raster", "visible", 0.9, "back faces culled: the box and a rim (measured 1.00)");
        atLeast("inverted-hull-outline", "vxgi 64", "visible", 0.9, "back faces culled: the box and a rim (measured 1.00)");
        for (const char* m : {"pt 16 spp", "pt gpu 16 spp"})
            upTo("inverted-hull-outline", m, "visible", 0.1, "the failure the case exists for: one-sided faces solid (measured 0.014)");
        return b;
    }();
    return bounds;
}

} // namespace lucent
