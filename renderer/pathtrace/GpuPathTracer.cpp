#include "GpuPathTracer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lucent {

namespace {

constexpr int kGroupSize = 64; // local_size_x of the per-pixel and per-ray kernels
constexpr int kFilterTable = 256;
constexpr int kFilterInverse = 1024;
constexpr GLuint kQueueHeaderWords = 8; // QUEUE_HEADER_WORDS in pathtrace_state.glsl
constexpr int kPathStateBytes = 10 * 16; // PathState in pathtrace_state.glsl
constexpr std::size_t kFilmVec4s = 4;    // FILM_VEC4S in pathtrace_state.glsl
constexpr std::size_t kSortKeys = 512;   // SORT_KEY_COUNT in pathtrace_sort.glsl
constexpr GLbitfield kBarrier = GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT;

/// Word offsets in the queue buffer (pathtrace_state.glsl, pathtrace_sort.glsl): the headers,
/// queues A and B, then with sorting the sorted queue, its keys, the unsorted keys and the bins.
struct QueueLayout
{
    std::size_t pixels;
    std::size_t queue(int i) const { return kQueueHeaderWords + std::size_t(i) * pixels; }
    std::size_t sortedQueue() const { return kQueueHeaderWords + 2 * pixels; }
    std::size_t sortedKeys() const { return kQueueHeaderWords + 3 * pixels; }
    std::size_t bins() const { return kQueueHeaderWords + 5 * pixels; }
    std::size_t sortedCount() const { return bins() + kSortKeys; }
    std::size_t words(bool sorting) const { return sorting ? sortedCount() + 1 : kQueueHeaderWords + 2 * pixels; }
};

gl::Program sortProgram(bool sorting, const std::filesystem::path& root, const char* file)
{
    return sorting ? gl::Program::compute(root, file) : gl::Program();
}

/// The Blackman-Harris window's inverse CDF at evenly spaced values, built as CpuPathTracer
/// builds its table, so camera rays land where the CPU backend puts them.
std::vector<float> blackmanHarrisInverse(float width)
{
    std::vector<float> cdf(kFilterTable);
    double sum = 0.0;
    for (int i = 0; i < kFilterTable; ++i) {
        double t = (i + 0.5) / kFilterTable;
        sum += 0.35875 - 0.48829 * std::cos(2 * M_PI * t) + 0.14128 * std::cos(4 * M_PI * t) - 0.01168 * std::cos(6 * M_PI * t);
        cdf[i] = float(sum);
    }
    for (float& c : cdf)
        c /= float(sum);
    std::vector<float> inverse(kFilterInverse + 1);
    for (int k = 0; k <= kFilterInverse; ++k) {
        float u = float(k) / kFilterInverse;
        auto it = std::lower_bound(cdf.begin(), cdf.end(), u);
        int i = std::min(int(it - cdf.begin()), kFilterTable - 1);
        float lo = i ? cdf[i - 1] : 0.0f;
        float span = cdf[i] - lo;
        float f = span > 0.0f ? std::clamp((u - lo) / span, 0.0f, 1.0f) : 0.5f;
        inverse[k] = ((float(i) + f) / kFilterTable - 0.5f) * width;
    }
    return inverse;
}

/// One entry when `v` is empty: an empty buffer cannot be bound.
template <class T>
void uploadNonEmpty(gl::Buffer& b, std::vector<T> v)
{
    if (v.empty())
        v.emplace_back();
    b.upload(v);
}

struct EmissiveRecord
{
    glm::vec4 p0, e1, e2, normal;
    glm::ivec4 owner; // entry, triangle in the concatenated order, material, 0
};
static_assert(sizeof(EmissiveRecord) == 80);

} // namespace

GpuPathTracer::GpuPathTracer(const PathTraceScene& scene, const RenderCamera& camera, int width, int height,
                             const PathTraceSettings& settings, const std::filesystem::path& shaderRoot)
    : m_settings(settings), m_camera(camera), m_width(std::max(width, 1)), m_height(std::max(height, 1)),
      m_bvh(scene.scene(), scene.bvh()),
      m_cameraRays(gl::Program::compute(shaderRoot, "pathtrace_camera.comp")),
      // With the heat AOV, the traversal's counters are compiled in (and only then).
      m_bounce(gl::Program::compute(shaderRoot, "pathtrace_bounce.comp",
                                    settings.traversalHeat ? "#define SCENE_TRAVERSAL_COUNT 1\n" : "")),
      m_prepare(gl::Program::compute(shaderRoot, "pathtrace_prepare.comp")),
      m_accumulate(gl::Program::compute(shaderRoot, "pathtrace_accumulate.comp")),
      m_sortKeys(sortProgram(settings.sortRays, shaderRoot, "pathtrace_sort_keys.comp")),
      m_sortScan(sortProgram(settings.sortRays, shaderRoot, "pathtrace_sort_scan.comp")),
      m_sortScatter(sortProgram(settings.sortRays, shaderRoot, "pathtrace_sort_scatter.comp"))
{
    uploadScene(scene);
    const std::size_t pixels = std::size_t(m_width) * m_height;
    m_paths.upload(std::vector<std::uint8_t>(pixels * kPathStateBytes));
    m_queues.upload(std::vector<std::uint32_t>(QueueLayout{pixels}.words(m_settings.sortRays)));
    glm::vec3 lo, hi;
    scene.scene().worldBounds(lo, hi);
    if (lo.x <= hi.x) {
        m_sceneMin = lo;
        const glm::vec3 extent = hi - lo;
        for (int a = 0; a < 3; ++a)
            m_cellsPerUnit[a] = extent[a] > 0.0f && std::isfinite(extent[a]) ? 4.0f / extent[a] : 0.0f;
    }
    m_filter.upload(blackmanHarrisInverse(m_settings.filterWidth));
    restart();
}

void GpuPathTracer::uploadScene(const PathTraceScene& pts)
{
    const RenderScene& scene = pts.scene();
    const SceneBvh& bvh = pts.bvh();

    std::vector<float> vertices;
    vertices.reserve(scene.vertices.size() * 18);
    for (const RenderVertex& v : scene.vertices) {
        const float f[18] = {v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z,
                             v.uv.x, v.uv.y, v.tangent.x, v.tangent.y, v.tangent.z, v.tangent.w,
                             v.uv1.x, v.uv1.y, v.color.x, v.color.y, v.color.z, v.color.w};
        vertices.insert(vertices.end(), f, f + 18);
    }
    uploadNonEmpty(m_vertices, std::move(vertices));

    // Per triangle in GpuSceneBvh's concatenated order: its vertices and material as
    // PathTraceScene::interpolate finds them.
    std::vector<glm::ivec4> triangles(std::max<std::size_t>(m_bvh.triangleCount(), 1), glm::ivec4(0, 0, 0, -1));
    for (std::size_t m = 0; m < bvh.blases().size(); ++m) {
        const SceneBlas& b = bvh.blases()[m];
        const std::uint32_t base = m_bvh.meshTriangleBase()[m];
        if (!b.built || base == ~0u)
            continue;
        for (std::size_t t = 0; t < b.triangles.size(); ++t) {
            const glm::uvec3 vi = b.triangleVertices[t];
            const std::int32_t material = b.materials.empty() ? -1 : scene.primitives[b.primitiveOf[t]].material;
            triangles[base + t] = glm::ivec4(int(vi.x), int(vi.y), int(vi.z), material);
        }
    }
    m_triangles.upload(triangles);

    m_materialCount = int(scene.materials.size());
    uploadNonEmpty(m_materials, scene.materials);

    std::vector<glm::ivec4> textures;
    std::vector<std::uint32_t> texels;
    for (const RenderTexture& t : scene.textures) {
        const bool valid = t.data && t.width > 0 && t.height > 0;
        textures.emplace_back(int(texels.size()), valid ? t.width : 0, valid ? t.height : 0, t.srgb ? 1 : 0);
        textures.emplace_back(t.wrapS, t.wrapT, t.magFilter, 0);
        if (!valid)
            continue;
        const std::size_t n = std::size_t(t.width) * t.height;
        const std::size_t at = texels.size();
        texels.resize(at + n);
        std::memcpy(texels.data() + at, t.data, n * 4); // RGBA8 bytes: unpackUnorm4x8 reads r first
    }
    m_textureCount = int(scene.textures.size());
    uploadNonEmpty(m_textures, std::move(textures));
    uploadNonEmpty(m_texels, std::move(texels));

    m_lightCount = int(pts.lights().size());
    uploadNonEmpty(m_lights, pts.lights());

    // Emissive triangles with the TLAS entry whose frame interpolate() uses.
    std::vector<std::uint32_t> entryOf(scene.instances.size(), 0);
    const auto tlasInstances = bvh.tlasInstances();
    for (std::size_t e = 0; e < tlasInstances.size(); ++e)
        entryOf[tlasInstances[e]] = std::uint32_t(e);
    std::vector<EmissiveRecord> emissive;
    for (const PathTraceScene::EmissiveTriangle& t : pts.emissiveTriangles())
        emissive.push_back({glm::vec4(t.p0, 0.0f), glm::vec4(t.e1, 0.0f), glm::vec4(t.e2, 0.0f), glm::vec4(t.normal, 0.0f),
                            glm::ivec4(int(entryOf[t.instance]), int(m_bvh.meshTriangleBase()[t.mesh] + t.meshTriangle),
                                       t.material, 0)});
    m_emissiveCount = int(emissive.size());
    uploadNonEmpty(m_emissive, std::move(emissive));

    std::vector<float> tables = pts.emissiveCdf();
    tables.insert(tables.end(), pts.emissionWeights().begin(), pts.emissionWeights().end());
    // The image environment's texels and CDFs follow (shared/EnvironmentSampling.h's layout).
    if (const EnvironmentMap* map = pts.environmentMap()) {
        m_environmentBase = int(tables.size());
        m_environmentParams = map->params();
        tables.insert(tables.end(), map->table().begin(), map->table().end());
    }
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    if (double(tables.size()) * sizeof(float) > double(maxBlock) || tables.size() > std::size_t(INT32_MAX))
        throw std::runtime_error("the light tables (" + std::to_string(tables.size() * sizeof(float) >> 20) +
                                 " MiB with the environment map) exceed this GPU's storage buffer limit of " +
                                 std::to_string(maxBlock >> 20) + " MiB");
    uploadNonEmpty(m_tables, std::move(tables));

    m_emissiveSelect = pts.emissiveSelectProbability();
    m_emissiveTotal = pts.emissiveTotal();
    m_environment = pts.environment();
    m_hasAlpha = pts.hasAlphaMaterials();
}

void GpuPathTracer::restart()
{
    m_samples = 0;
    m_film.upload(std::vector<glm::vec4>(std::size_t(m_width) * m_height * kFilmVec4s, glm::vec4(0.0f)));
}

void GpuPathTracer::reportMemory(MemoryReport& r) const
{
    r.addGpu(MemorySubsystem::Geometry, m_vertices.capacity() + m_triangles.capacity());
    r.addGpu(MemorySubsystem::Textures, m_textures.capacity() + m_texels.capacity());
    r.addGpu(MemorySubsystem::Bvh, m_bvh.gpuBytes());
    r.addCpu(MemorySubsystem::Bvh, m_bvh.cpuBytes());
    r.addGpu(MemorySubsystem::PathTrace, m_paths.capacity() + m_queues.capacity() + m_film.capacity() + m_filter.capacity());
    r.addGpu(MemorySubsystem::Other, m_materials.capacity() + m_lights.capacity() + m_emissive.capacity() + m_tables.capacity());
}

void GpuPathTracer::bindAll() const
{
    m_bvh.bind(0);
    m_vertices.bindBase(GL_SHADER_STORAGE_BUFFER, 4);
    m_triangles.bindBase(GL_SHADER_STORAGE_BUFFER, 5);
    m_materials.bindBase(GL_SHADER_STORAGE_BUFFER, 6);
    m_textures.bindBase(GL_SHADER_STORAGE_BUFFER, 7);
    m_texels.bindBase(GL_SHADER_STORAGE_BUFFER, 8);
    m_lights.bindBase(GL_SHADER_STORAGE_BUFFER, 9);
    m_emissive.bindBase(GL_SHADER_STORAGE_BUFFER, 10);
    m_tables.bindBase(GL_SHADER_STORAGE_BUFFER, 11);
    m_paths.bindBase(GL_SHADER_STORAGE_BUFFER, 12);
    m_queues.bindBase(GL_SHADER_STORAGE_BUFFER, 13);
    m_film.bindBase(GL_SHADER_STORAGE_BUFFER, 14);
    m_filter.bindBase(GL_SHADER_STORAGE_BUFFER, 15);
}

void GpuPathTracer::renderPass()
{
    const int pixels = m_width * m_height;
    const GLuint groups = GLuint((pixels + kGroupSize - 1) / kGroupSize);
    bindAll();
    const QueueLayout layout{std::size_t(pixels)};

    // Queue A holds every pixel's camera ray; queue B collects the first bounce's survivors.
    const std::uint32_t headers[8] = {groups, 1, 1, std::uint32_t(pixels), 0, 1, 1, 0};
    glNamedBufferSubData(m_queues.id(), 0, sizeof headers, headers);
    glMemoryBarrier(kBarrier);

    const gl::Program& cam = m_cameraRays;
    cam.set("width", m_width);
    cam.set("height", m_height);
    cam.set("pass", m_samples);
    cam.set("seed", int(m_settings.seed));
    cam.set("boxFilter", m_settings.filter == PixelFilter::Box ? 1 : 0);
    cam.set("filterTableSize", kFilterInverse);
    cam.set("cameraToWorld", glm::inverse(m_camera.view));
    cam.set("orthographic", m_camera.orthographic ? 1 : 0);
    cam.set("ymag", m_camera.ymag);
    cam.set("tanHalfFov", std::tan(0.5f * m_camera.yfov));
    cam.set("apertureRadius", m_settings.apertureRadius);
    cam.set("focusDistance", m_settings.focusDistance);
    cam.use();
    glDispatchCompute(groups, 1, 1);
    glMemoryBarrier(kBarrier);

    const gl::Program& b = m_bounce;
    b.set("materialCount", m_materialCount);
    b.set("textureCount", m_textureCount);
    b.set("lightCount", m_lightCount);
    b.set("emissiveCount", m_emissiveCount);
    b.set("emissiveSelect", m_emissiveSelect);
    b.set("emissiveTotal", m_emissiveTotal);
    b.set("environment", m_environment);
    b.set("environmentBase", m_environmentBase);
    b.set("environmentWidth", m_environmentParams.width);
    b.set("environmentHeight", m_environmentParams.height);
    b.set("environmentStrength", m_environmentParams.strength);
    b.set("environmentRotation", glm::vec2(m_environmentParams.cosRotation, m_environmentParams.sinRotation));
    b.set("hasAlpha", m_hasAlpha ? 1 : 0);
    b.set("pass", m_samples);
    b.set("seed", int(m_settings.seed));
    b.set("maxBounces", m_settings.maxBounces);
    b.set("russianRouletteDepth", m_settings.russianRouletteDepth);
    b.set("clampIndirect", m_settings.clampIndirect);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, m_queues.id());
    // Every live path has the same depth, so bounce k runs the loop body at depth k; at depth
    // maxBounces + 1 a path only collects the emission it hits and ends.
    const int iterations = std::max(m_settings.maxBounces, 0) + 2;
    for (int k = 0; k < iterations; ++k) {
        const int in = k % 2, out = 1 - in;
        // After the camera rays' bounce, a sorted queue is the input: its count is the one in
        // the header of the queue it was sorted from.
        const bool sortedInput = m_settings.sortRays && k > 0;
        b.set("inHeader", 4 * in);
        b.set("outHeader", 4 * out);
        b.set("inQueue", int(sortedInput ? layout.sortedQueue() : layout.queue(in)));
        b.set("outQueue", int(layout.queue(out)));
        b.use();
        glDispatchComputeIndirect(GLintptr(in * 16));
        glMemoryBarrier(kBarrier);
        m_prepare.set("consumedHeader", 4 * in);
        m_prepare.set("nextHeader", 4 * out);
        m_prepare.use();
        glDispatchCompute(1, 1, 1);
        glMemoryBarrier(kBarrier);
        if (m_settings.sortRays && k + 1 < iterations)
            sortQueue(4 * out, int(layout.queue(out)));
    }
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);

    m_accumulate.set("pixelCount", pixels);
    m_accumulate.use();
    glDispatchCompute(groups, 1, 1);
    glMemoryBarrier(kBarrier);
    ++m_samples;
}

void GpuPathTracer::sortQueue(int header, int queue) const
{
    const QueueLayout layout{std::size_t(m_width) * m_height};
    const GLuint zero = 0;
    glClearNamedBufferSubData(m_queues.id(), GL_R32UI, GLintptr(layout.bins() * 4), GLsizeiptr(kSortKeys * 4), GL_RED_INTEGER,
                              GL_UNSIGNED_INT, &zero);
    glMemoryBarrier(kBarrier);
    const int pixels = m_width * m_height;
    // The header's dispatch size (set by pathtrace_prepare) covers the queue, 64 a group.
    const GLintptr dispatch = GLintptr(header) * 4;
    // The three kernels read the sort's regions by the queue size; two of them read the queue.
    const auto queueUniforms = [&](const gl::Program& p) {
        p.set("header", header);
        p.set("queue", queue);
        p.set("pixelCount", pixels);
    };
    queueUniforms(m_sortKeys);
    m_sortKeys.set("sceneMin", m_sceneMin);
    m_sortKeys.set("cellsPerUnit", m_cellsPerUnit);
    m_sortKeys.use();
    glDispatchComputeIndirect(dispatch);
    glMemoryBarrier(kBarrier);
    m_sortScan.set("pixelCount", pixels);
    m_sortScan.use();
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(kBarrier);
    queueUniforms(m_sortScatter);
    m_sortScatter.use();
    glDispatchComputeIndirect(dispatch);
    glMemoryBarrier(kBarrier);
}

std::vector<std::uint32_t> GpuPathTracer::lastSortedKeys() const
{
    if (!m_settings.sortRays)
        return {};
    const QueueLayout layout{std::size_t(m_width) * m_height};
    std::uint32_t count = 0;
    glGetNamedBufferSubData(m_queues.id(), GLintptr(layout.sortedCount() * 4), 4, &count);
    std::vector<std::uint32_t> keys(std::min<std::size_t>(count, layout.pixels));
    if (!keys.empty())
        glGetNamedBufferSubData(m_queues.id(), GLintptr(layout.sortedKeys() * 4), GLsizeiptr(keys.size() * 4), keys.data());
    return keys;
}

Film GpuPathTracer::film() const
{
    Film f(m_width, m_height, m_settings.traversalHeat);
    const std::size_t pixels = std::size_t(m_width) * m_height;
    std::vector<glm::vec4> sums(pixels * kFilmVec4s);
    glGetNamedBufferSubData(m_film.id(), 0, GLsizeiptr(sums.size() * sizeof(glm::vec4)), sums.data());
    for (int y = 0; y < m_height; ++y)
        for (int x = 0; x < m_width; ++x) {
            const std::size_t i = (std::size_t(y) * m_width + x) * kFilmVec4s;
            f.add(x, y, glm::vec3(sums[i]), glm::vec3(sums[i + 1]), glm::vec3(sums[i + 2]), sums[i + 1].w);
            f.addHeat(x, y, sums[i].w, sums[i + 2].w);
            f.addEmission(x, y, glm::vec3(sums[i + 3]));
            f.setLuminanceSquareSum(x, y, sums[i + 3].w);
        }
    // Film keeps sums and divides by its pass count: the sums above hold m_samples passes.
    for (int s = 0; s < m_samples; ++s)
        f.finishPass();
    return f;
}

} // namespace lucent
