// lucent-bench-bvh SCENE... [--json FILE] [--rays N] [--repeat N]: our BVH builders and traversal against
// Embree 3 on the same triangles and rays, in one run (see bench/README.md).
#include "BenchRays.h"
#include "BenchReport.h"
#include "BenchRunner.h"
#include "BenchScene.h"

#include <embree3/rtcore.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using namespace lucent;

namespace {

constexpr double requiredAgreement = 0.999;

int usage()
{
    std::fprintf(stderr,
                 "usage: lucent-bench-bvh SCENE... [--json FILE] [--rays N] [--repeat N]\n"
                 "  SCENE: a scene file, FILE@rotYDEG (rotated about Y), or :default (the built-in scene)\n"
                 "  --rays N: about N primary rays (a square image; default 262144 = 512x512)\n"
                 "  --repeat N: builds and ray sets timed N times, the best kept (default 3)\n");
    return 2;
}

bool parseCount(const std::string& s, int* out)
{
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
    return ec == std::errc() && end == s.data() + s.size() && *out > 0;
}

void onEmbreeError(void*, RTCError code, const char* message)
{
    std::fprintf(stderr, "lucent-bench-bvh: Embree error %d: %s\n", int(code), message ? message : "");
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> specs;
    std::string jsonPath;
    BenchSettings settings;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--json" && i + 1 < argc) {
            jsonPath = argv[++i];
        } else if (a == "--rays" && i + 1 < argc) {
            int n = 0;
            if (!parseCount(argv[++i], &n))
                return usage();
            settings.side = std::max(1, int(std::lround(std::sqrt(double(n)))));
        } else if (a == "--repeat" && i + 1 < argc) {
            int n = 0;
            if (!parseCount(argv[++i], &n))
                return usage();
            settings.buildRepetitions = settings.rayRepetitions = n;
        } else if (a.rfind("--", 0) == 0) {
            return usage();
        } else {
            specs.push_back(a);
        }
    }
    if (specs.empty())
        return usage();

    RTCDevice device = rtcNewDevice(nullptr);
    if (!device) {
        std::fprintf(stderr, "lucent-bench-bvh: rtcNewDevice failed\n");
        return 1;
    }
    rtcSetDeviceErrorFunction(device, onEmbreeError, nullptr);

    const BvhBuildOptions& o = settings.options;
    std::printf("Embree %d.%d.%d; %u hardware threads (builds use all; rays traced on one thread)\n",
                int(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION_MAJOR)),
                int(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION_MINOR)),
                int(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION_PATCH)), std::thread::hardware_concurrency());
    std::printf("both builders: leaves of at most %u triangles, SAH costs C_t = %g, C_i = %g; split budget %.2f x "
                "triangles (lucent-high pre-splitting, embree-high spatial splits)\n",
                o.maxLeafTriangles, double(o.traversalCost), double(o.triangleCost), double(o.splitBudget));
    std::printf("build ms: best of %d; lucent: buildBvh; embree: rtcBuildBVH into GpuBvhNode\n",
                settings.buildRepetitions);
    std::printf("rays/s: best of %d, single thread, per thread CPU second; lucent: intersectClosest; embree: "
                "rtcIntersect1 on an Embree scene at the same quality; agreement: hit/miss equal to rtcIntersect1 on "
                "the HIGH scene; repetitions go round the builders and tracers\n",
                settings.rayRepetitions);
    std::printf("%s\n\n", BenchRays::describe(settings.side, "1e-5 x the scene diagonal", settings.seed).c_str());
    std::fflush(stdout);

    std::vector<BenchRecord> rows;
    bool failed = false;
    const BenchRunner runner(device, settings);
    for (const std::string& spec : specs) {
        BenchScene scene;
        std::string error;
        if (!BenchScene::load(spec, &scene, &error)) {
            std::fprintf(stderr, "lucent-bench-bvh: %s\n", error.c_str());
            failed = true;
            continue;
        }
        std::vector<BenchRecord> sceneRows = runner.run(scene);
        rows.insert(rows.end(), sceneRows.begin(), sceneRows.end());
    }
    rtcReleaseDevice(device);

    std::printf("%s\n%s", BenchReport::table(rows).c_str(), BenchReport::ratios(rows).c_str());
    for (const BenchRecord& r : rows)
        if (!(r.agreement >= requiredAgreement)) {
            std::printf("FAILED: %s %s agrees with rtcIntersect1 on %.4f%% of rays (need %.1f%%)\n", r.scene.c_str(),
                        r.builder.c_str(), 100.0 * r.agreement, 100.0 * requiredAgreement);
            failed = true;
        }
    if (!jsonPath.empty()) {
        std::ofstream out(jsonPath, std::ios::binary | std::ios::trunc);
        out << BenchReport::json(rows);
        if (!out.flush()) {
            std::fprintf(stderr, "lucent-bench-bvh: cannot write %s\n", jsonPath.c_str());
            failed = true;
        }
    }
    return failed ? 1 : 0;
}
