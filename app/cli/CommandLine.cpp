#include "CommandLine.h"

#include "BenchCommand.h"
#include "ChartCommand.h"
#include "InfoCommand.h"
#include "RenderCommand.h"
#include "VideoCommand.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace lucent {

namespace {
void printUsage()
{
    std::puts("usage:\n"
              "  lucent [SCENE]                    open the editor (default scene if none)\n"
              "  lucent render [SCENE] -o FILE [--width W --height H] [--camera NAME]\n"
              "                 [--animation N] [--time SECONDS]\n"
              "                                    render a frame headless (.png sRGB, .exr linear),\n"
              "                                    posed by animation N at a time\n"
              "               [--method raster|vxgi|pt] [--voxel-res N]\n"
              "               [--grid-min X,Y,Z --grid-max X,Y,Z] [--ray-traced-shadows] [--bloom]\n"
              "                                    raster: direct light and the ambient term;\n"
              "                                    vxgi: direct light and voxel cone traced\n"
              "                                    indirect light, N voxels along the grid's\n"
              "                                    longest side (64-512, default 128) over the\n"
              "                                    scene's box or the one given;\n"
              "                                    --ray-traced-shadows: shadows by rays\n"
              "                                    through the scene BVH, not shadow maps;\n"
              "                                    --bloom [--bloom-strength S --bloom-threshold T]:\n"
              "                                    light above T spreads (PNG only)\n"
              "               [--ssao [--ssao-radius R --ssao-intensity I]]\n"
              "                                    ambient occlusion from the depth buffer within\n"
              "                                    R scene units (default 0.5), I 0-4 (default 1)\n"
              "               [--taa]                 temporal anti-aliasing: 16 jittered frames\n"
              "               [--ssr]                 screen-space reflections on glossy surfaces\n"
              "               [--atmosphere]          a scattering sky behind the scene, in its\n"
              "                                    ambient light and the path tracer's environment\n"
              "               [--fog [--fog-density D]]  volumetric light: fog lit by the sun and\n"
              "                                    the point and spot lights through their shadow\n"
              "                                    maps (D per unit, 0.05)\n"
              "               [--oit]                 order-independent transparency: blended\n"
              "                                    surfaces composited per pixel in depth order\n"
              "               [--render-scale S]      draw S x S of the pixels (0.5-1); with --taa\n"
              "                                    upscaled temporally, else stretched\n"
              "               [--tonemapper aces|agx] [--exposure E]\n"
              "                                    PNG's display transform (default aces, 1)\n"
              "               [--default-settings]    start from the default render settings, not\n"
              "                                    the ones the file was saved with (the options\n"
              "                                    above turn effects on over either)\n"
              "               [--backend cpu|gpu] [--spp N | --time-limit S]\n"
              "               [--max-bounces B] [--seed N] [--environment R,G,B|FILE] [--heat]\n"
              "               [--environment-strength S] [--environment-rotation DEG] [--denoise]\n"
              "               [--sort-rays]          gpu: live paths sorted between bounces by\n"
              "                                    their next ray's origin cell and octant\n"
              "                                    pt: path traced (EXR adds albedo, normal and\n"
              "                                    depth channels; B = 0: direct light only;\n"
              "                                    --heat: BVH nodes and triangles per camera ray\n"
              "                                    as heat.nodes and heat.triangles; --denoise:\n"
              "                                    the image denoised, the EXR keeping the noisy\n"
              "                                    one as noisy.R/G/B)\n"
              "                                    FILE: an equirectangular .hdr/.exr, +Y up as\n"
              "                                    Blender maps it, turned DEG about +Y; S scales\n"
              "                                    the environment (FILE, R,G,B or the sky)\n"
              "  lucent video [SCENE] -o OUT.mp4|DIR [--fps F] [--method raster|vxgi|pt]\n"
              "               [--spp N] [--denoise] [--width W --height H] [--frames A:B]\n"
              "               [--animation N] [--camera NAME] [--crf Q]\n"
              "                                    render the animation (default the first,\n"
              "                                    all of it) as an H.264 MP4, or as\n"
              "                                    DIR/frame_00000.png... numbered by absolute\n"
              "                                    frame; A:B: frames A to B-1 only\n"
              "  lucent video --from-frames DIR -o OUT.mp4 [--fps F]\n"
              "                                    assemble rendered frames into a video\n"
              "  lucent info SCENE [--json]        print what the scene holds\n"
              "  lucent info --gpu [SCENE] [--json]\n"
              "                                    the GL version and renderer, every effect\n"
              "                                    with its state (the scene's saved settings\n"
              "                                    or the defaults) and every optional GL path:\n"
              "                                    active, fallback or unused\n"
              "  lucent info --memory [SCENE] [--json] [--width W --height H] [--grid N] [--pt]\n"
              "                                    render one VXGI frame and print the memory\n"
              "                                    each subsystem allocated, CPU and GPU side\n"
              "  lucent bench load [SCENE] [--repeat N] [--json]\n"
              "                                    time a load (import, image decoding, render\n"
              "                                    input) and report peak memory against the\n"
              "                                    decoded data size\n"
              "  lucent bench bvh [SCENE] [--quality fast|medium|high] [--json]\n"
              "                                    the scene's BVHs: SAH, EPO, size, build time\n"
              "  lucent bench raster [SCENE] [--width W --height H] [--frames N] [--json]\n"
              "                                    raster frame times: culling, shadow maps\n"
              "                                    cached or redrawn, ray-traced shadows, VXGI\n"
              "  lucent bench frame [SCENE] [--size WxH] [--frames N] [--warmup N] [--vxgi]\n"
              "               [--bloom] [--ssao] [--ssr] [--atmosphere] [--fog] [--taa] [--render-scale S]\n"
              "               [--shadows on|off]\n"
              "               [--json FILE]\n"
              "                                    one frame's passes timed (shadows, cull,\n"
              "                                    G-buffer, lighting, VXGI, bloom, tonemap...):\n"
              "                                    median and min GPU ms (timer queries) and\n"
              "                                    share, each pass's wall time run to its end\n"
              "                                    alone, the frame's wall and CPU time;\n"
              "                                    default 1280x720, 20 frames after 3\n"
              "                                    warm-up ones\n"
              "  lucent bench quality [SCENE...] [--json FILE] [--chart FILE.png] [--camera NAME]\n"
              "               [--width W --height H] [--reference-spp N] [--reference-backend auto|gpu|cpu]\n"
              "               [--cpu-max-spp N] [--cache DIR] [--quick]\n"
              "                                    speed against accuracy: a path-traced\n"
              "                                    reference (N spp, default 1024, cached in\n"
              "                                    DIR, default ~/.cache/lucent/references),\n"
              "                                    then raster, VXGI at grid 64/128/256/384, pt at\n"
              "                                    1-256 spp (CPU up to 16) and denoised pt at\n"
              "                                    1/4/16 spp, each timed and compared (RMSE,\n"
              "                                    relative MSE, SSIM, FLIP); 320x180 default;\n"
              "                                    --quick: grid 64, 1 and 4 spp only\n"
              "  lucent bench stability [--case ID...] [--markdown FILE] [--json FILE] [--images DIR] [--list]\n"
              "                                    scenes built to break each method (light\n"
              "                                    leaks, fireflies, slivers, far from the\n"
              "                                    origin, NaN input...), measured against fixed\n"
              "                                    bounds: docs/STABILITY.md; exit 1 on a failure\n"
              "  lucent chart quality FILE.json -o FILE.png [--metric relmse|rmse|flip|ssim]\n"
              "               [--title T] [--width W --height H]\n"
              "                                    the error-against-time chart (log-log, one\n"
              "                                    curve per method and backend) of the\n"
              "                                    records of bench quality --json; ssim is\n"
              "                                    drawn as 1 - SSIM; 1200x800 default\n"
              "  lucent --help                     this text");
}
} // namespace

int runCommandLine(int argc, char** argv)
{
    if (argc < 2)
        return -1;
    std::vector<std::string> args(argv + 2, argv + argc);
    if (std::strcmp(argv[1], "render") == 0)
        return runRenderCommand(args);
    if (std::strcmp(argv[1], "info") == 0)
        return runInfoCommand(args);
    if (std::strcmp(argv[1], "bench") == 0)
        return runBenchCommand(args);
    if (std::strcmp(argv[1], "video") == 0)
        return runVideoCommand(args);
    if (std::strcmp(argv[1], "chart") == 0)
        return runChartCommand(args);
    if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        printUsage();
        return 0;
    }
    return -1;
}

} // namespace lucent
