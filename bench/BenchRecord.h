#pragma once
// One row of the benchmark: one builder on one scene.

#include <string>

namespace lucent {

struct BenchRecord
{
    std::string scene;
    std::string builder; ///< lucent-fast, lucent-medium, lucent-high, embree-medium, embree-high
    double buildMs = 0;  ///< best of the build repetitions, all cores
    double sah = 0, epo = 0;
    std::size_t nodes = 0, leaves = 0, references = 0, triangles = 0;
    unsigned maxDepth = 0;
    double bytesPerTriangle = 0;
    /// Single thread, best of the repetitions: our traversal on our trees, in the faster of the
    /// two layouts (`layout`); rtcIntersect1 on an Embree scene committed at the same quality for
    /// the embree rows.
    double primaryMrays = 0, diffuseMrays = 0;
    /// Lucent rows: "binary" (the GpuBvhNode tree) or "wide" (WideBvh collapsed from it), the
    /// layout whose figures primaryMrays and diffuseMrays are (more rays per second over both
    /// ray sets), and each layout's own figures.
    std::string layout{};
    double binaryPrimaryMrays = 0, binaryDiffuseMrays = 0;
    double widePrimaryMrays = 0, wideDiffuseMrays = 0;
    /// buildWideBvh's time (one thread), best of the build repetitions; all rows.
    double wideBuildMs = 0;
    /// Embree rows only: our traversal on Embree's rtcBuildBVH tree (tree quality apart from
    /// traversal code), and rtcCommitScene's time for the scene rtcIntersect1 traces.
    double treePrimaryMrays = 0, treeDiffuseMrays = 0;
    double treeWidePrimaryMrays = 0, treeWideDiffuseMrays = 0; ///< the same in the wide layout
    double commitMs = 0;
    /// Fraction of rays whose hit/miss matches rtcIntersect1 on Embree's HIGH scene (the
    /// reference), over both ray sets; the worst of the row's tracers.
    double agreement = 0;
};

} // namespace lucent
