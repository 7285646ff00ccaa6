#include "RenderCommand.h"

#include "HeadlessRender.h"
#include "SceneArgument.h"
#include "RenderSettings.h"

#include <glm/glm.hpp>

#include <chrono>
#include <functional>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lucent {

namespace {

/// An option that takes one number in a range and may switch its effect on.
struct NumberOption
{
    const char* name;
    float lo, hi;
    bool aboveLo; ///< lo itself is not allowed
    float RenderSettings::*field;
    bool RenderSettings::*enables; ///< the effect the number belongs to, or null
};

constexpr NumberOption kNumberOptions[] = {
    {"--bloom-strength", 0.0f, 1e4f, false, &RenderSettings::bloomStrength, &RenderSettings::bloom},
    {"--bloom-threshold", 0.0f, 1e4f, false, &RenderSettings::bloomThreshold, &RenderSettings::bloom},
    {"--ssao-radius", 0.0f, 1e4f, true, &RenderSettings::ssaoRadius, &RenderSettings::ssao},
    {"--ssao-intensity", 0.0f, 4.0f, false, &RenderSettings::ssaoIntensity, &RenderSettings::ssao},
    {"--exposure", 0.0f, 1e4f, true, &RenderSettings::exposure, nullptr},
    {"--fog-density", 0.0f, 100.0f, true, &RenderSettings::fogDensity, &RenderSettings::volumetric},
    {"--render-scale", RenderSettings::kMinRenderScale, 1.0f, false, &RenderSettings::renderScale, nullptr},
};

/// Reads the number after args[i] (moving i past it) into the option's field; false, having
/// said what it needs, when it is missing, not a number or out of range.
bool readNumberOption(const NumberOption& o, const std::vector<std::string>& args, std::size_t& i, RenderSettings& settings)
{
    float v = 0.0f;
    int used = -1;
    const bool ok = i + 1 < args.size() && std::sscanf(args[i + 1].c_str(), "%f%n", &v, &used) == 1 &&
                    used == int(args[i + 1].size()) && (o.aboveLo ? v > o.lo : v >= o.lo) && v <= o.hi;
    if (!ok) {
        std::fprintf(stderr, "lucent render: %s needs a number %s %g, at most %g\n", o.name, o.aboveLo ? "above" : "from",
                     double(o.lo), double(o.hi));
        return false;
    }
    ++i;
    settings.*o.field = v;
    if (o.enables)
        settings.*o.enables = true;
    return true;
}

const NumberOption* numberOption(const std::string& name)
{
    for (const NumberOption& o : kNumberOptions)
        if (name == o.name)
            return &o;
    return nullptr;
}
} // namespace

int runRenderCommand(const std::vector<std::string>& args)
{
    HeadlessRenderRequest req;
    std::string scenePath;
    bool gridMinSet = false, gridMaxSet = false;
    // The render settings start as the file saved them (its LUCENT_editor extension), as the
    // editor would draw it, unless --default-settings; the options then change them, in order.
    bool savedSettings = true;
    std::vector<std::function<void(RenderSettings&)>> settingEdits;
    auto turnOn = [&](bool RenderSettings::*field) { settingEdits.push_back([field](RenderSettings& s) { s.*field = true; }); };
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](const char* name) -> const std::string* {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "lucent render: %s needs a value\n", name);
                return nullptr;
            }
            return &args[++i];
        };
        if (a == "-o" || a == "--output") {
            const std::string* v = value("-o");
            if (!v)
                return 2;
            req.output = *v;
        } else if (a == "--width" || a == "--height") {
            const std::string* v = value(a.c_str());
            if (!v || !parsePositive(*v, a == "--width" ? &req.width : &req.height)) {
                std::fprintf(stderr, "lucent render: %s needs a positive integer\n", a.c_str());
                return 2;
            }
        } else if (a == "--animation") {
            const std::string* v = value("--animation");
            int n = 0;
            if (!v || !(parsePositive(*v, &n) || *v == "0")) {
                std::fprintf(stderr, "lucent render: --animation needs an animation index\n");
                return 2;
            }
            req.animation = *v == "0" ? 0 : n;
        } else if (a == "--time") {
            const std::string* v = value("--time");
            char* end = nullptr;
            req.time = v ? std::strtof(v->c_str(), &end) : 0.0f;
            if (!v || end == v->c_str() || *end != '\0' || !std::isfinite(req.time)) {
                std::fprintf(stderr, "lucent render: --time needs seconds\n");
                return 2;
            }
            if (req.animation < 0)
                req.animation = 0;
        } else if (a == "--camera") {
            const std::string* v = value("--camera");
            if (!v)
                return 2;
            req.cameraName = *v;
        } else if (a == "--method" || a == "--backend") {
            const std::string* v = value(a.c_str());
            if (!v)
                return 2;
            if (a == "--method" && *v != "raster" && *v != "vxgi" && *v != "pt") {
                std::fprintf(stderr, "lucent render: --method is raster, vxgi or pt\n");
                return 2;
            }
            if (a == "--backend" && *v != "cpu" && *v != "gpu") {
                std::fprintf(stderr, "lucent render: --backend is cpu or gpu, not %s\n", v->c_str());
                return 2;
            }
            if (a == "--method")
                req.method = *v;
            else
                req.backend = *v;
        } else if (a == "--spp" || a == "--max-bounces" || a == "--seed") {
            const std::string* v = value(a.c_str());
            int n = 0;
            if (!v || !(parsePositive(*v, &n) || (*v == "0" && a != "--spp"))) {
                std::fprintf(stderr, "lucent render: %s needs a %s integer\n", a.c_str(), a == "--spp" ? "positive" : "non-negative");
                return 2;
            }
            if (a == "--spp")
                req.samples = n;
            else if (a == "--seed")
                req.seed = unsigned(n);
            else
                req.maxBounces = n;
        } else if (a == "--time-limit") {
            const std::string* v = value("--time-limit");
            char* end = nullptr;
            req.seconds = v ? std::strtod(v->c_str(), &end) : 0.0;
            if (!v || end == v->c_str() || *end != '\0' || !(req.seconds > 0.0) || !std::isfinite(req.seconds)) {
                std::fprintf(stderr, "lucent render: --time-limit needs seconds\n");
                return 2;
            }
        } else if (a == "--environment") {
            const std::string* v = value("--environment");
            if (!v)
                return 2;
            // R,G,B or one value, all of the text; anything that does not look like numbers is
            // an image file (so "2k.hdr" is not read as 2).
            float c[3] = {0, 0, 0};
            int used = -1;
            int got = std::sscanf(v->c_str(), "%f,%f,%f%n", &c[0], &c[1], &c[2], &used) == 3 && used == int(v->size()) ? 3 : 0;
            if (!got && std::sscanf(v->c_str(), "%f%n", &c[0], &used) == 1 && used == int(v->size())) {
                got = 1;
                c[1] = c[2] = c[0];
            }
            const bool numeric = v->find_first_not_of("0123456789.,+-eE") == std::string::npos;
            if (!got && !numeric) {
                req.environmentFile = *v;
                req.hasEnvironment = false;
                continue;
            }
            if (!got || !(c[0] >= 0 && c[1] >= 0 && c[2] >= 0) || !std::isfinite(c[0] + c[1] + c[2])) {
                std::fprintf(stderr, "lucent render: --environment needs R,G,B, one value or an .hdr/.exr file\n");
                return 2;
            }
            req.hasEnvironment = true;
            req.environmentFile.clear();
            for (int k = 0; k < 3; ++k)
                req.environment[k] = c[k];
        } else if (a == "--environment-strength" || a == "--environment-rotation") {
            const std::string* v = value(a.c_str());
            char* end = nullptr;
            float f = v ? std::strtof(v->c_str(), &end) : 0.0f;
            const bool strength = a == "--environment-strength";
            if (!v || end == v->c_str() || *end != '\0' || !std::isfinite(f) || (strength && f < 0.0f)) {
                std::fprintf(stderr, "lucent render: %s needs %s\n", a.c_str(), strength ? "a non-negative number" : "degrees");
                return 2;
            }
            (strength ? req.environmentStrength : req.environmentRotation) = f;
        } else if (a == "--voxel-res") {
            const std::string* v = value("--voxel-res");
            int n = 0;
            if (!v || !parsePositive(*v, &n) || n < VoxelGridSettings::kMinResolution || n > VoxelGridSettings::kMaxResolution) {
                std::fprintf(stderr, "lucent render: --voxel-res needs an integer from %d to %d\n",
                             VoxelGridSettings::kMinResolution, VoxelGridSettings::kMaxResolution);
                return 2;
            }
            req.voxelResolution = n;
        } else if (a == "--grid-min" || a == "--grid-max") {
            const std::string* v = value(a.c_str());
            float c[3] = {0, 0, 0};
            int used = -1;
            if (!v || std::sscanf(v->c_str(), "%f,%f,%f%n", &c[0], &c[1], &c[2], &used) != 3 || used != int(v->size()) ||
                !std::isfinite(c[0] + c[1] + c[2])) {
                std::fprintf(stderr, "lucent render: %s needs X,Y,Z\n", a.c_str());
                return 2;
            }
            (a == "--grid-min" ? gridMinSet : gridMaxSet) = true;
            (a == "--grid-min" ? req.gridMin : req.gridMax) = glm::vec3(c[0], c[1], c[2]);
        } else if (a == "--heat") {
            req.heat = true;
        } else if (a == "--sort-rays") {
            req.sortRays = true;
        } else if (a == "--denoise") {
            req.denoise = true;
        } else if (a == "--ray-traced-shadows") {
            turnOn(&RenderSettings::rayTracedShadows);
        } else if (a == "--bloom") {
            turnOn(&RenderSettings::bloom);
        } else if (const NumberOption* o = numberOption(a)) {
            RenderSettings parsed;
            if (!readNumberOption(*o, args, i, parsed))
                return 2;
            settingEdits.push_back([o, v = parsed.*o->field](RenderSettings& s) {
                s.*o->field = v;
                if (o->enables)
                    s.*o->enables = true;
            });
        } else if (a == "--ssao") {
            turnOn(&RenderSettings::ssao);
        } else if (a == "--taa") {
            turnOn(&RenderSettings::taa);
        } else if (a == "--ssr") {
            turnOn(&RenderSettings::ssr);
        } else if (a == "--atmosphere") {
            turnOn(&RenderSettings::atmosphere);
        } else if (a == "--fog") {
            turnOn(&RenderSettings::volumetric);
        } else if (a == "--oit") {
            turnOn(&RenderSettings::oit);
        } else if (a == "--tonemapper") {
            const std::string v = i + 1 < args.size() ? args[++i] : std::string();
            if (v != "aces" && v != "agx") {
                std::fprintf(stderr, "lucent render: --tonemapper needs aces or agx\n");
                return 2;
            }
            const Tonemapper t = v == "agx" ? Tonemapper::Agx : Tonemapper::Aces;
            settingEdits.push_back([t](RenderSettings& s) { s.tonemapper = t; });
        } else if (a == "--default-settings") {
            savedSettings = false;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "lucent render: unknown option %s\n", a.c_str());
            return 2;
        } else if (scenePath.empty()) {
            scenePath = a;
        } else {
            std::fprintf(stderr, "lucent render: more than one scene given\n");
            return 2;
        }
    }
    if (req.output.empty()) {
        std::fprintf(stderr, "lucent render: -o FILE is required\n");
        return 2;
    }
    if (gridMinSet != gridMaxSet) {
        std::fprintf(stderr, "lucent render: --grid-min and --grid-max go together\n");
        return 2;
    }
    if (gridMinSet) {
        if (!glm::all(glm::lessThan(req.gridMin, req.gridMax))) {
            std::fprintf(stderr, "lucent render: --grid-min must be below --grid-max on every axis\n");
            return 2;
        }
        req.hasGridBounds = true;
    }
    Scene scene;
    if (!loadSceneArgument(scenePath, &scene))
        return 1;
    req.render = savedSettings ? scene.editor.render : RenderSettings{};
    for (const auto& edit : settingEdits)
        edit(req.render);
    auto t0 = std::chrono::steady_clock::now();
    std::string error = renderSceneToFile(scene, req);
    if (!error.empty()) {
        std::fprintf(stderr, "lucent render: error: %s\n", error.c_str());
        return 1;
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("wrote %s (%dx%d, %.2f s)\n", req.output.c_str(), req.width, req.height, s);
    return 0;
}

} // namespace lucent
