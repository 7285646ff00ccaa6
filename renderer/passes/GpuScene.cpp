#include "GpuScene.h"

#include "DefaultMaterial.h"
#include "RenderSettings.h"

#include <algorithm>
#include <atomic>
#include <unordered_set>

namespace lucent {

GpuScene::GpuScene()
{
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    m_vao = gl::GlHandle<gl::deleteVertexArray>(vao);
    const struct { GLuint loc; GLint size; GLuint offset; } attribs[] = {
        {0, 3, offsetof(RenderVertex, position)}, {1, 3, offsetof(RenderVertex, normal)},
        {2, 2, offsetof(RenderVertex, uv)}, {3, 4, offsetof(RenderVertex, tangent)},
        {4, 2, offsetof(RenderVertex, uv1)}, {5, 4, offsetof(RenderVertex, color)}};
    for (const auto& a : attribs) {
        glEnableVertexArrayAttrib(vao, a.loc);
        glVertexArrayAttribFormat(vao, a.loc, a.size, GL_FLOAT, GL_FALSE, a.offset);
        glVertexArrayAttribBinding(vao, a.loc, 0);
    }
    // Location 6: the draw's instance for multi-draw batches (mesh.vert's inDrawInstance), read
    // from buffer binding 1 with the divisor drawScene sets; enabled only while it draws them.
    glVertexArrayAttribIFormat(vao, kDrawInstanceAttribute, 1, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao, kDrawInstanceAttribute, kDrawInstanceBinding);
    const unsigned char white[4] = {255, 255, 255, 255};
    const unsigned char flat[4] = {128, 128, 255, 255};
    m_white.create2D(GL_RGBA8, 1, 1, 1);
    m_white.upload(0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    m_flatNormal.create2D(GL_RGBA8, 1, 1, 1);
    m_flatNormal.upload(0, GL_RGBA, GL_UNSIGNED_BYTE, flat);
}

void GpuScene::update(RenderScene newScene, unsigned changes)
{
    m_scene = std::move(newScene);
    upload(changes);
}

void GpuScene::upload(unsigned changes)
{
    const RenderScene& scene = m_scene;
    if (changes & (RenderChangeGeometry | RenderChangeInstances)) {
        // One counter for all scenes: a CullPass moved to another GpuScene never sees its old value.
        static std::atomic<std::uint64_t> generations{0};
        m_drawGeneration = ++generations;
    }
    if (changes & RenderChangeGeometry) {
        // The editor refreshes its scene in place (clear() keeps capacity): a smaller scene
        // after a large one gives the difference back (a no-op when the sizes match).
        m_scene.vertices.shrink_to_fit();
        m_scene.indices.shrink_to_fit();
        m_scene.primitives.shrink_to_fit();
        m_scene.meshes.shrink_to_fit();
        m_vertices.upload(scene.vertices);
        m_indices.upload(scene.indices);
        glVertexArrayVertexBuffer(m_vao.id(), 0, m_vertices.id(), 0, sizeof(RenderVertex));
        glVertexArrayElementBuffer(m_vao.id(), m_indices.id());
    }
    if (changes & RenderChangeInstances)
        m_scene.instances.shrink_to_fit();
    if (changes & RenderChangeMaterials) {
        // The table ends with glTF's default material, which primitives without one draw with
        // (materialSlot): the first material, or a zeroed one, would draw them black or wrong.
        std::vector<shared::GpuMaterial> table = scene.materials;
        table.push_back(shared::gltfDefaultMaterial());
        m_materials.upload(table);
    }
    if (changes & RenderChangeLights)
        m_lights.upload(scene.lights.empty() ? std::vector<shared::GpuLight>(1) : scene.lights);
    if (changes & RenderChangeTextures) {
        m_textures.resize(scene.textures.size());
        m_textureSources.resize(scene.textures.size());
        for (std::size_t i = 0; i < scene.textures.size(); ++i) {
            const RenderTexture& t = scene.textures[i];
            const bool usable = t.data && t.width > 0 && t.height > 0;
            const TextureSource source{usable ? t.data : nullptr, t.width, t.height, t.srgb,
                                       t.wrapS, t.wrapT, t.minFilter, t.magFilter};
            if (source == m_textureSources[i] && (m_textures[i].id() != 0) == usable)
                continue;
            m_textureSources[i] = source;
            gl::Texture& tex = m_textures[i];
            tex = gl::Texture();
            if (!usable)
                continue;
            tex.create2D(t.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, t.width, t.height, 0);
            tex.upload(0, GL_RGBA, GL_UNSIGNED_BYTE, t.data);
            tex.generateMipmaps();
            bool mipmapped = t.minFilter >= GL_NEAREST_MIPMAP_NEAREST && t.minFilter <= GL_LINEAR_MIPMAP_LINEAR;
            tex.setFilter(mipmapped ? GLenum(t.minFilter) : GL_LINEAR_MIPMAP_LINEAR,
                          t.magFilter == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
            tex.setWrap(GLenum(t.wrapS), GLenum(t.wrapT));
        }
    }
}

std::size_t GpuScene::textureBytes() const
{
    std::size_t n = m_white.bytes() + m_flatNormal.bytes();
    for (const gl::Texture& t : m_textures)
        n += t.bytes();
    return n;
}

void GpuScene::reportMemory(MemoryReport& r) const
{
    const RenderScene& s = m_scene;
    r.addCpu(MemorySubsystem::Geometry, vectorBytes(s.vertices) + vectorBytes(s.indices) + vectorBytes(s.primitives) +
                                            vectorBytes(s.meshes) + vectorBytes(s.instances));
    // The node-mesh map: libstdc++ allocates a node (next pointer, value, cached hash) per entry
    // and a bucket array.
    r.addCpu(MemorySubsystem::Geometry, s.nodeMeshes.size() * (sizeof(void*) + sizeof(std::pair<const std::uint64_t, std::uint32_t>) + sizeof(std::size_t)) +
                                            s.nodeMeshes.bucket_count() * sizeof(void*));
    // Decoded pixels are shared (with the document, between textures naming one image): each
    // buffer counts once.
    std::unordered_set<const void*> images;
    std::size_t pixels = 0;
    for (const RenderTexture& t : s.textures)
        if (t.rgba && images.insert(t.rgba.get()).second)
            pixels += t.rgba->capacity();
    r.addCpu(MemorySubsystem::Textures, pixels + vectorBytes(s.textures) + vectorBytes(m_textures) + vectorBytes(m_textureSources));
    r.addCpu(MemorySubsystem::Other, vectorBytes(s.materials) + vectorBytes(s.lights));

    r.addGpu(MemorySubsystem::Geometry, m_vertices.capacity() + m_indices.capacity());
    r.addGpu(MemorySubsystem::Textures, textureBytes());
    r.addGpu(MemorySubsystem::Other, m_materials.capacity() + m_lights.capacity());
}

void GpuScene::bindMaterialTextures(int material) const
{
    auto bindSlot = [&](GLuint unit, int texture, const gl::Texture& fallback) {
        if (texture >= 0 && texture < int(m_textures.size()) && m_textures[texture].id())
            m_textures[texture].bind(unit);
        else
            fallback.bind(unit);
    };
    if (material < 0 || material >= int(m_scene.materials.size())) {
        for (GLuint u = 0; u < 5; ++u)
            (u == 2 ? m_flatNormal : m_white).bind(u);
        return;
    }
    const shared::GpuMaterial& m = m_scene.materials[material];
    bindSlot(0, m.baseColorTexture, m_white);
    bindSlot(1, m.metallicRoughnessTexture, m_white);
    bindSlot(2, m.normalTexture, m_flatNormal);
    bindSlot(3, m.occlusionTexture, m_white);
    bindSlot(4, m.emissiveTexture, m_white);
}

} // namespace lucent
