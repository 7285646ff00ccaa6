#include "OitPass.h"

#include "DrawList.h"
#include "ForwardPass.h"

#include "OitLayers.h"

namespace lucent {

namespace {
constexpr std::size_t kPixelBytes = OIT_PIXEL_UINTS * 4;
constexpr std::size_t kColourBytes = OIT_LAYERS * 8; // two packHalf2x16 a layer
constexpr std::size_t kCountBytes = 4;

/// Immutable storage of `bytes`, contents undefined until cleared or written.
gl::GlHandle<gl::deleteBuffer> storage(std::size_t bytes)
{
    GLuint id = 0;
    glCreateBuffers(1, &id);
    glNamedBufferStorage(id, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    return gl::GlHandle<gl::deleteBuffer>(id);
}
} // namespace

OitPass::OitPass(const std::filesystem::path& root)
    : m_mapped(gl::Program::graphics(root, "mesh.vert", "forward.frag", "#define OIT 1")),
      m_rayTraced(gl::Program::graphics(root, "mesh.vert", "forward.frag", "#define OIT 1\n#define RAY_TRACED_SHADOWS 1")),
      m_resolve(gl::Program::compute(root, "oit_resolve.comp"))
{
}

std::size_t OitPass::bytesFor(int width, int height)
{
    return std::size_t(width) * std::size_t(height) * (kPixelBytes + kColourBytes + kCountBytes);
}

std::size_t OitPass::gpuBytes() const
{
    return m_pixels ? bytesFor(m_width, m_height) : 0;
}

void OitPass::release()
{
    m_pixels.reset();
    m_colours.reset();
    m_count = {};
    m_width = m_height = 0;
    m_gathered = false;
}

bool OitPass::hasBlended(const RenderScene& s)
{
    for (const RenderInstance& inst : s.instances) {
        if (inst.mesh >= s.meshes.size())
            continue;
        const RenderMesh& mesh = s.meshes[inst.mesh];
        for (std::uint32_t p = mesh.firstPrimitive; p < mesh.firstPrimitive + mesh.primitiveCount && p < s.primitives.size(); ++p) {
            const int m = s.primitives[p].material;
            if (m >= 0 && m < int(s.materials.size()) && s.materials[std::size_t(m)].alphaMode == ALPHA_BLEND)
                return true;
        }
    }
    return false;
}

void OitPass::allocate(int width, int height)
{
    if (m_pixels && width == m_width && height == m_height)
        return;
    release();
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    m_pixels = storage(pixels * kPixelBytes);
    m_colours = storage(pixels * kColourBytes);
    m_count.create2D(GL_R32UI, width, height, 1);
    m_width = width;
    m_height = height;
}

int OitPass::gather(const GpuScene& gpu, const GbufferPass& target, const LightingInputs& in, const DrawFilter& filter,
                    long long* triangles)
{
    m_gathered = false;
    if (!hasBlended(gpu.scene())) {
        release(); // memory follows the scene: none without blended surfaces
        return 0;
    }
    const gl::Framebuffer& fb = target.target();
    allocate(fb.width(), fb.height());
    // Empty layers, no claims, an empty tail and no fragments counted.
    const GLuint zero = 0;
    glClearNamedBufferData(m_pixels.id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glClearTexImage(m_count.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);

    const gl::Program& p = in.shadowBvh ? m_rayTraced : m_mapped;
    fb.bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    ForwardPass::useShading(p, gpu, in);
    p.set("uOitWidth", m_width);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, m_pixels.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, m_colours.id());
    glBindImageTexture(1, m_count.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    DrawFilter blended = filter;
    blended.opaque = false;
    blended.blended = true;
    // No sort: any order gives the same layers.
    p.set("uOitPhase", 0);
    int calls = drawScene(gpu, p, blended);
    // The second draw reads the keys the first one settled.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    p.set("uOitPhase", 1);
    calls += drawScene(gpu, p, blended, triangles);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    m_gathered = true;
    return calls;
}

void OitPass::resolve(const GbufferPass& target)
{
    if (!m_gathered)
        return;
    const gl::Framebuffer& fb = target.target();
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
    m_resolve.use();
    glUniform2i(m_resolve.location("uSize"), fb.width(), fb.height());
    m_resolve.set("uOitWidth", m_width);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, m_pixels.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, m_colours.id());
    glBindImageTexture(1, m_count.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
    glDispatchCompute(GLuint((fb.width() + 7) / 8), GLuint((fb.height() + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
