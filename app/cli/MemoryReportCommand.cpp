#include "MemoryReportCommand.h"

#include "MemoryReport.h"
#include "Renderer.h"
#include "SceneArgument.h"
#include "ShaderRoot.h"
#include "bvh/SceneBvh.h"
#include "context/EglContext.h"
#include "document/RenderSceneBuilder.h"
#include "passes/VoxelGridLayout.h"
#include "passes/VoxelizePass.h"
#include "pathtrace/GpuPathTracer.h"
#include "pathtrace/PathTraceScene.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <optional>

namespace lucent {

namespace {

struct MemoryRequest
{
    std::string scene; ///< empty: the built-in scene
    bool json = false;
    int width = 1280, height = 720;
    int grid = 0; ///< 0: the default resolution
    bool pathTracer = false;
};

/// One row of the voxel table: what the grid costs at `resolution` voxels along this scene's
/// longest side.
struct VoxelRow
{
    int resolution = 0;
    VoxelGridLayout layout;
    std::size_t computedBytes = 0;           ///< VoxelGridLayout::gpuBytes: the allocation's own sizing
    std::optional<std::size_t> measuredBytes; ///< the renderer's grid as allocated, where cheap
};

/// Resolutions up to this are voxelized for real; above it the grid (hundreds of MiB at 384) is
/// only sized.
constexpr int kMeasuredUpTo = 128;

double mib(std::size_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

bool parse(const std::vector<std::string>& args, MemoryRequest& req)
{
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](int* out) {
            if (i + 1 >= args.size() || !parsePositive(args[i + 1], out)) {
                std::fprintf(stderr, "lucent info --memory: %s needs a positive integer\n", a.c_str());
                return false;
            }
            ++i;
            return true;
        };
        if (a == "--json")
            req.json = true;
        else if (a == "--pt")
            req.pathTracer = true;
        else if (a == "--width" || a == "--height" || a == "--grid") {
            if (!value(a == "--width" ? &req.width : a == "--height" ? &req.height : &req.grid))
                return false;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "lucent info --memory: unknown option %s\n", a.c_str());
            return false;
        } else if (req.scene.empty())
            req.scene = a;
        else {
            std::fprintf(stderr, "lucent info --memory: more than one scene given\n");
            return false;
        }
    }
    if (req.width > 16384 || req.height > 16384) {
        std::fprintf(stderr, "lucent info --memory: width and height must be at most 16384\n");
        return false;
    }
    if (req.grid && (req.grid < VoxelGridSettings::kMinResolution || req.grid > VoxelGridSettings::kMaxResolution)) {
        std::fprintf(stderr, "lucent info --memory: --grid must be between %d and %d\n", VoxelGridSettings::kMinResolution,
                     VoxelGridSettings::kMaxResolution);
        return false;
    }
    return true;
}

QJsonObject toJson(const MemoryRequest& req, const MemoryReport& r, std::size_t triangles, int grid,
                   const std::vector<VoxelRow>& voxels)
{
    QJsonObject o;
    o["scene"] = req.scene.empty() ? QStringLiteral("(built-in)") : QString::fromStdString(req.scene);
    o["width"] = req.width;
    o["height"] = req.height;
    o["grid"] = grid;
    o["pathTracer"] = req.pathTracer;
    o["triangles"] = double(triangles);
    QJsonArray rows;
    for (const MemoryUse& u : r.rows)
        rows.append(QJsonObject{{"subsystem", MemoryReport::key(u.subsystem)},
                                {"label", MemoryReport::label(u.subsystem)},
                                {"cpuBytes", double(u.cpuBytes)},
                                {"gpuBytes", double(u.gpuBytes)}});
    o["subsystems"] = rows;
    o["total"] = QJsonObject{{"cpuBytes", double(r.cpuTotal())}, {"gpuBytes", double(r.gpuTotal())}};
    const MemoryUse& g = r[MemorySubsystem::Geometry];
    const MemoryUse& b = r[MemorySubsystem::Bvh];
    const double t = double(std::max<std::size_t>(triangles, 1));
    o["bytesPerTriangle"] = QJsonObject{{"cpu", double(g.cpuBytes + b.cpuBytes) / t},
                                        {"gpu", double(g.gpuBytes + b.gpuBytes) / t},
                                        {"total", double(g.cpuBytes + b.cpuBytes + g.gpuBytes + b.gpuBytes) / t}};
    QJsonArray table;
    for (const VoxelRow& v : voxels) {
        QJsonObject row{{"resolution", v.resolution},
                        {"size", QJsonArray{v.layout.size.x, v.layout.size.y, v.layout.size.z}},
                        {"computedBytes", double(v.computedBytes)},
                        {"source", v.measuredBytes ? "measured" : "computed"}};
        row["measuredBytes"] = v.measuredBytes ? QJsonValue(double(*v.measuredBytes)) : QJsonValue();
        table.append(row);
    }
    o["voxelGrid"] = table;
    return o;
}

void printTable(const MemoryRequest& req, const MemoryReport& r, std::size_t triangles, int grid,
                const std::vector<VoxelRow>& voxels)
{
    std::printf("Memory of %s at %d x %d: one VXGI frame (grid %d, ray-traced shadows)%s\n\n",
                req.scene.empty() ? "the built-in scene" : req.scene.c_str(), req.width, req.height, grid,
                req.pathTracer ? " and the GPU path tracer" : "");
    std::printf("%-22s %12s %12s\n", "subsystem", "CPU MiB", "GPU MiB");
    for (const MemoryUse& u : r.rows)
        std::printf("%-22s %12.3f %12.3f\n", MemoryReport::label(u.subsystem), mib(u.cpuBytes), mib(u.gpuBytes));
    std::printf("%-22s %12.3f %12.3f\n\n", "total", mib(r.cpuTotal()), mib(r.gpuTotal()));
    const MemoryUse& g = r[MemorySubsystem::Geometry];
    const MemoryUse& b = r[MemorySubsystem::Bvh];
    const double t = double(std::max<std::size_t>(triangles, 1));
    std::printf("triangles %zu; geometry + BVH per triangle: %.1f bytes CPU, %.1f bytes GPU, %.1f in all\n\n", triangles,
                double(g.cpuBytes + b.cpuBytes) / t, double(g.gpuBytes + b.gpuBytes) / t,
                double(g.cpuBytes + b.cpuBytes + g.gpuBytes + b.gpuBytes) / t);
    std::printf("Voxel grid by resolution (this scene's box; measured: allocated by the renderer, computed:\n"
                "sized by the same VoxelGridLayout::textures() the allocation uses)\n");
    std::printf("%-6s %-16s %14s %14s\n", "grid", "voxels", "measured MiB", "computed MiB");
    for (const VoxelRow& v : voxels) {
        const std::string size = std::to_string(v.layout.size.x) + " x " + std::to_string(v.layout.size.y) + " x " +
                                 std::to_string(v.layout.size.z);
        if (v.measuredBytes)
            std::printf("%-6d %-16s %14.3f %14.3f\n", v.resolution, size.c_str(), mib(*v.measuredBytes), mib(v.computedBytes));
        else
            std::printf("%-6d %-16s %14s %14.3f\n", v.resolution, size.c_str(), "-", mib(v.computedBytes));
    }
}

} // namespace

int runMemoryReportCommand(const std::vector<std::string>& args)
{
    MemoryRequest req;
    if (!parse(args, req))
        return 2;
    Scene scene;
    if (!loadSceneArgument(req.scene, &scene))
        return 1;
    try {
        EglContext context;
        Renderer renderer(findShaderRoot());
        renderer.updateScene(RenderSceneBuilder::build(scene), RenderChangeAll);
        // Everything the raster path can hold: VXGI (grid, mips, cone targets), shadow maps
        // (voxelization reads them) and the shadow BVH of ray-traced shadows.
        RenderSettings& settings = renderer.settings();
        settings.vxgi = true;
        settings.rayTracedShadows = true;
        if (req.grid)
            settings.voxels.resolution = req.grid;
        const int grid = settings.voxels.resolution;
        const RenderCamera camera = RenderSceneBuilder::renderCamera(scene, {}, Pose{}, &renderer.scene());
        renderer.render(camera, req.width, req.height);
        renderer.present(0, req.width, req.height);
        MemoryReport report = renderer.memoryReport();

        if (req.pathTracer) {
            // Over the renderer's own scene copy, as the editor's path tracer shares the scene.
            const RenderScene& rs = renderer.scene();
            SceneBvh bvh;
            bvh.build(rs);
            PathTraceSettings pt;
            PathTraceScene pts(rs, bvh, pt);
            GpuPathTracer tracer(pts, camera, req.width, req.height, pt, findShaderRoot());
            tracer.renderPass();
            const Film film = tracer.film();
            tracer.reportMemory(report);
            report.addCpu(MemorySubsystem::Bvh, bvh.bytes());
            report.addCpu(MemorySubsystem::PathTrace, pts.bytes() + film.bytes());
        }
        const std::size_t triangles = renderer.scene().triangleCount();

        // The voxel table: the small grids voxelized for real (a small frame will do), the
        // large ones sized without allocating.
        glm::vec3 lo, hi;
        renderer.scene().worldBounds(lo, hi);
        std::vector<VoxelRow> voxels;
        for (int resolution : {64, 128, 256, 384}) {
            VoxelRow row;
            row.resolution = resolution;
            VoxelGridSettings vs = settings.voxels;
            vs.resolution = resolution;
            row.layout = VoxelGridLayout::compute(vs, lo, hi, camera.position());
            row.computedBytes = row.layout.gpuBytes();
            if (resolution <= kMeasuredUpTo) {
                settings.voxels.resolution = resolution;
                renderer.render(camera, 64, 64);
                row.measuredBytes = renderer.voxels().gpuBytes();
            }
            voxels.push_back(row);
        }
        if (req.json)
            std::printf("%s\n", QJsonDocument(toJson(req, report, triangles, grid, voxels)).toJson(QJsonDocument::Compact).constData());
        else
            printTable(req, report, triangles, grid, voxels);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent info --memory: %s\n", e.what());
        return 1;
    }
    return 0;
}

} // namespace lucent
