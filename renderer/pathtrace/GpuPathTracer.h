#pragma once
// Unidirectional path tracing on the GPU as a GL 4.5 compute wavefront: a camera-ray kernel
// fills the first ray queue, then per bounce one intersect-and-shade kernel runs over the alive
// paths (shaders/pathtrace_bounce.comp: the two-level traversal, PathTraceScene's surface and
// light code in GLSL, the shared BSDF and random numbers) and appends the survivors to the other
// queue through an atomic counter; a one-invocation kernel turns that counter into the next
// glDispatchComputeIndirect. A last kernel adds each pixel's sample to the film sums.
// Same estimator and random streams per (pixel, pass, bounce, seed) as CpuPathTracer, so the
// two backends' images differ by noise only. Needs a current GL 4.5 context for its lifetime.
// With settings.traversalHeat the bounce kernel is compiled with the traversal's counters and
// the first bounce sums the camera rays' heat into the film (the same counts as SceneBvh's
// counting query: both walk the binary BLASes). With settings.sortRays a counting sort between
// bounces orders the live paths by a key of their next ray (pathtrace_sort_*.comp).

#include "Film.h"
#include "GpuSceneBvh.h"
#include "PathTraceScene.h"
#include "PathTraceSettings.h"
#include "MemoryReport.h"
#include "gl/Buffer.h"
#include "gl/Program.h"

#include <filesystem>

namespace lucent {

class GpuPathTracer
{
public:
    /// `scene` is read during construction only (everything is uploaded). Throws
    /// gl::ShaderError when a kernel does not compile.
    GpuPathTracer(const PathTraceScene& scene, const RenderCamera& camera, int width, int height,
                  const PathTraceSettings& settings, const std::filesystem::path& shaderRoot);

    /// Adds one sample per pixel (all kernels queued; the next film() waits for them).
    void renderPass();
    void restart();
    int samples() const { return m_samples; }

    /// Downloads the sums into a Film (means over samples()).
    Film film() const;
    const PathTraceSettings& settings() const { return m_settings; }
    /// With settings.sortRays: the keys of the last queue sorted (the last bounce's input), in
    /// the order its paths ran. Empty without sorting. Reads back (waits for the GPU).
    std::vector<std::uint32_t> lastSortedKeys() const;
    /// Adds its GPU buffers: the scene's geometry, textures and BVH copies to those subsystems,
    /// the path state, queues and film sums to path tracing, the rest to other.
    void reportMemory(MemoryReport& report) const;

private:
    void uploadScene(const PathTraceScene& scene);
    void bindAll() const;
    /// The queue at word `queue` (its header at word `header`) into the sorted queue.
    void sortQueue(int header, int queue) const;

    PathTraceSettings m_settings;
    RenderCamera m_camera;
    int m_width, m_height;
    int m_samples = 0;
    GpuSceneBvh m_bvh;
    gl::Program m_cameraRays, m_bounce, m_prepare, m_accumulate;
    gl::Program m_sortKeys, m_sortScan, m_sortScatter; ///< compiled only with settings.sortRays
    glm::vec3 m_sceneMin{0.0f}, m_cellsPerUnit{0.0f};  ///< the sort key's cells: 4 per axis of the scene box
    gl::Buffer m_vertices, m_triangles, m_materials, m_textures, m_texels, m_lights, m_emissive, m_tables;
    gl::Buffer m_paths, m_queues, m_film, m_filter;
    int m_materialCount = 0, m_textureCount = 0, m_lightCount = 0, m_emissiveCount = 0;
    float m_emissiveSelect = 0.0f;
    float m_emissiveTotal = 0.0f;
    glm::vec3 m_environment{0.0f};
    int m_environmentBase = -1; ///< the image environment's table in m_tables; -1: constant
    shared::EnvironmentParams m_environmentParams{1, 1, 1.0f, 1.0f, 0.0f};
    bool m_hasAlpha = false;
};

} // namespace lucent
