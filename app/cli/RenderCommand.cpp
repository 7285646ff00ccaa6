#include "RenderCommand.h"

#include "HeadlessRender.h"
#include "SceneArgument.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lucent {

int runRenderCommand(const std::vector<std::string>& args)
{
    HeadlessRenderRequest req;
    std::string scenePath;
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
    Scene scene;
    if (!loadSceneArgument(scenePath, &scene))
        return 1;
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
