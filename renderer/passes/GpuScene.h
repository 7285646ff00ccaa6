#pragma once
// The RenderScene on the GPU: vertex/index buffers, material and light tables, textures.
// Uploads only what the change flags name.

#include "MemoryReport.h"
#include "gl/Buffer.h"
#include "gl/GlHandle.h"
#include "gl/Texture.h"
#include "scene/RenderScene.h"

#include <vector>

namespace lucent {

class GpuScene
{
public:
    GpuScene();
    /// The vertex array's instanced attribute (and its buffer binding) that multi-draw batches
    /// pass each draw's instance index through (shaders/mesh.vert, inDrawInstance).
    static constexpr GLuint kDrawInstanceAttribute = 6, kDrawInstanceBinding = 1;
    void update(RenderScene scene, unsigned changes);
    /// Lets the caller change the CPU copy in place, then uploads what `changes` names.
    template <class Edit>
    void edit(Edit&& editFn, unsigned changes)
    {
        editFn(m_scene);
        upload(changes);
    }

    const RenderScene& scene() const { return m_scene; }
    GLuint vertexArray() const { return m_vao.id(); }
    const gl::Buffer& materials() const { return m_materials; }
    /// The row of materials() a primitive of material `material` draws with: its own, or past
    /// the scene's the glTF default material (none, or one out of range).
    int materialSlot(int material) const
    {
        const int count = int(m_scene.materials.size());
        return material >= 0 && material < count ? material : count;
    }
    const gl::Buffer& lights() const { return m_lights; }
    /// Binds a primitive's material textures to units 0-4 (neutral textures where unset).
    void bindMaterialTextures(int material) const;
    /// GPU bytes of the scene's textures as allocated (mips included, the neutral ones too).
    std::size_t textureBytes() const;
    /// Adds what this holds: the CPU copy (geometry, decoded pixels counted once per image,
    /// materials and lights) and the GPU buffers and textures.
    void reportMemory(MemoryReport& report) const;
    /// Changes whenever the geometry or the instances do, and differs between GpuScenes: what
    /// CullPass rebuilds its draw table by.
    std::uint64_t drawGeneration() const { return m_drawGeneration; }

private:
    void upload(unsigned changes);

    RenderScene m_scene; // CPU copy for draw lists, bounds and picking
    gl::GlHandle<gl::deleteVertexArray> m_vao;
    gl::Buffer m_vertices, m_indices, m_materials, m_lights;
    std::vector<gl::Texture> m_textures;
    /// What each GL texture was made from: a texture whose source is unchanged is not
    /// uploaded again (textures arriving one by one from background decoding).
    struct TextureSource
    {
        const std::uint8_t* data = nullptr;
        int width = 0, height = 0;
        bool srgb = false;
        int wrapS = 0, wrapT = 0, minFilter = 0, magFilter = 0;
        bool operator==(const TextureSource&) const = default;
    };
    std::vector<TextureSource> m_textureSources;
    gl::Texture m_white, m_flatNormal;
    std::uint64_t m_drawGeneration = 0;
};

} // namespace lucent
