#include "VoxelizePass.h"

#include "DrawList.h"
#include "ShadowCubePass.h"
#include "ShadowPass.h"

#include <algorithm>

#ifndef GL_CONSERVATIVE_RASTERIZATION_NV
#define GL_CONSERVATIVE_RASTERIZATION_NV 0x9346
#endif

namespace lucent {

namespace {
int groups(int n, int local) { return (n + local - 1) / local; }
} // namespace

VoxelizePass::VoxelizePass(const std::filesystem::path& root, const GlCapabilities& caps)
    : m_voxelize(gl::Program::graphics(root, "mesh.vert", "voxelize.frag", "#define VOXELIZE 1")),
      m_merge(gl::Program::compute(root, "voxel_merge.comp")), m_mip(gl::Program::compute(root, "voxel_mip.comp")),
      m_mipAnisotropic(gl::Program::compute(root, "voxel_mip_anisotropic.comp")),
      m_empty(gl::createFramebuffer()), m_conservative(caps.conservativeRaster)
{
}

int VoxelizePass::voxelize(const GpuScene& gpu, const VoxelGridLayout& layout, const ShadowPass* shadow, int shadowLight)
{
    if (layout.empty()) {
        // Nothing to voxelize: the grid of a scene that had geometry is given back.
        release();
        m_layout = layout;
        return 0;
    }
    const glm::ivec3 n = layout.size;
    // Allocated as layout.textures() describes them, so VoxelGridLayout::gpuBytes() is what
    // these textures' bytes() add up to.
    const auto specs = layout.textures();
    auto create = [](gl::Texture& t, const VoxelTextureSpec& spec) {
        t.create3D(spec.format, spec.size.x, spec.size.y, spec.size.z, spec.levels);
    };
    if (m_layout.size != n || m_grid.id() == 0) {
        for (gl::Texture& c : m_channels)
            create(c, specs[0]);
    }
    if (m_layout.size != n || m_grid.id() == 0 || m_layout.anisotropic != layout.anisotropic) {
        create(m_grid, specs[1]);
        for (int d = 0; d < 6; ++d) {
            m_anisotropic[d] = gl::Texture();
            if (d < specs[2].count)
                create(m_anisotropic[d], specs[2]);
        }
    }
    m_layout = layout;
    int calls = 0;
    // Pass 0 holds direct light and emission; each further pass adds one bounce, cone traced
    // through the grid the pass before it left.
    for (int pass = 0; pass <= layout.bounces; ++pass) {
        calls += drawScene(gpu, shadow, shadowLight, pass > 0);
        merge();
        buildMips();
    }
    ++m_generation;
    return calls;
}

void VoxelizePass::release()
{
    m_grid = gl::Texture();
    for (gl::Texture& t : m_channels)
        t = gl::Texture();
    for (gl::Texture& t : m_anisotropic)
        t = gl::Texture();
    m_layout = VoxelGridLayout{};
}

std::size_t VoxelizePass::gpuBytes() const
{
    std::size_t n = m_grid.bytes();
    for (const gl::Texture& c : m_channels)
        n += c.bytes();
    for (const gl::Texture& a : m_anisotropic)
        n += a.bytes();
    return n;
}

int VoxelizePass::drawScene(const GpuScene& gpu, const ShadowPass* shadow, int shadowLight, bool indirect)
{
    const glm::ivec3 n = m_layout.size;
    const GLuint zero = 0;
    for (gl::Texture& c : m_channels)
        glClearTexImage(c.id(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);

    // The empty framebuffer is as large as the largest face of the grid; each axis's draw sets
    // the viewport to the face it looks at.
    const int side = std::max({n.x, n.y, n.z});
    glNamedFramebufferParameteri(m_empty.id(), GL_FRAMEBUFFER_DEFAULT_WIDTH, side);
    glNamedFramebufferParameteri(m_empty.id(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, side);
    glBindFramebuffer(GL_FRAMEBUFFER, m_empty.id());
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    if (m_conservative)
        glEnable(GL_CONSERVATIVE_RASTERIZATION_NV);

    const RenderScene& s = gpu.scene();
    m_voxelize.use();
    m_voxelize.set("uGridMin", m_layout.min);
    m_voxelize.set("uGridMax", m_layout.max);
    m_voxelize.set("uVoxelSize", m_layout.voxelSize);
    m_voxelize.set("uSkyRadiance", m_sky);
    glUniform3i(m_voxelize.location("uGridSize"), n.x, n.y, n.z);
    m_voxelize.set("uLightCount", int(s.lights.size()));
    gpu.lights().bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    ShadowPass::bindLookup(shadow, m_voxelize, shadowLight, 0.5f * (m_layout.min + m_layout.max));
    ShadowCubePass::bindLookup(m_pointShadows, m_voxelize);
    m_voxelize.set("uIndirect", indirect ? 1 : 0);
    m_voxelize.set("uUseAnisotropic", m_layout.anisotropic ? 1 : 0);
    if (indirect) {
        // voxelize.frag's units for the grid of the pass before (voxel_cone.glsl).
        m_grid.bind(6);
        if (m_layout.anisotropic)
            for (int d = 0; d < 6; ++d)
                m_anisotropic[d].bind(GLuint(7 + d));
    }
    for (int i = 0; i < 3; ++i)
        glBindImageTexture(GLuint(i), m_channels[i].id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);

    DrawFilter all;
    all.cullBackFaces = false;
    int calls = 0;
    // Seen along x the image plane is (y, z), along y (z, x), along z (x, y): mesh.vert's swizzle.
    const glm::ivec2 face[3] = {{n.y, n.z}, {n.z, n.x}, {n.x, n.y}};
    for (int axis = 0; axis < 3; ++axis) {
        glViewport(0, 0, face[axis].x, face[axis].y);
        m_voxelize.set("uAxis", axis);
        calls += lucent::drawScene(gpu, m_voxelize, all);
    }
    if (m_conservative)
        glDisable(GL_CONSERVATIVE_RASTERIZATION_NV);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    return calls;
}

void VoxelizePass::merge()
{
    const glm::ivec3 n = m_layout.size;
    m_merge.use();
    glUniform3i(m_merge.location("uGridSize"), n.x, n.y, n.z);
    for (int i = 0; i < 3; ++i)
        glBindImageTexture(GLuint(i), m_channels[i].id(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
    glBindImageTexture(3, m_grid.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glDispatchCompute(GLuint(groups(n.x, 4)), GLuint(groups(n.y, 4)), GLuint(groups(n.z, 4)));
}

void VoxelizePass::buildMips()
{
    const glm::ivec3 n = m_layout.size;
    if (m_layout.anisotropic) {
        m_mipAnisotropic.use();
        for (int direction = 0; direction < 6; ++direction) {
            m_mipAnisotropic.set("uAxis", direction / 2);
            m_mipAnisotropic.set("uSign", direction % 2 == 0 ? 1 : -1);
            const gl::Texture& target = m_anisotropic[direction];
            for (int level = 0; level < target.levels(); ++level) {
                glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
                const glm::ivec3 t = glm::max(n >> (level + 1), glm::ivec3(1));
                (level == 0 ? m_grid : target).bind(0);
                m_mipAnisotropic.set("uSourceLevel", level == 0 ? 0 : level - 1);
                glUniform3i(m_mipAnisotropic.location("uTargetSize"), t.x, t.y, t.z);
                glBindImageTexture(0, target.id(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
                glDispatchCompute(GLuint(groups(t.x, 4)), GLuint(groups(t.y, 4)), GLuint(groups(t.z, 4)));
            }
        }
    }
    m_mip.use();
    m_grid.bind(0);
    for (int level = 1; level < m_grid.levels(); ++level) {
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        const glm::ivec3 t = glm::max(n >> level, glm::ivec3(1));
        m_mip.set("uSourceLevel", level - 1);
        glUniform3i(m_mip.location("uTargetSize"), t.x, t.y, t.z);
        glBindImageTexture(0, m_grid.id(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        glDispatchCompute(GLuint(groups(t.x, 4)), GLuint(groups(t.y, 4)), GLuint(groups(t.z, 4)));
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
