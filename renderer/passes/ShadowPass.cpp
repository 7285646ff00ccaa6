#include "ShadowPass.h"

#include "DrawList.h"

#include "CameraRelative.h"

namespace lucent {

ShadowPass::ShadowPass(const std::filesystem::path& root)
    : m_program(gl::Program::graphics(root, "mesh.vert", "shadow.frag"))
{
}

int ShadowPass::render(const GpuScene& gpu, int lightIndex, int size)
{
    if (m_fb.width() != size) {
        m_fb.create(size, size, {}, GL_DEPTH_COMPONENT32F);
        GLuint d = m_fb.depth().id();
        glTextureParameteri(d, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTextureParameteri(d, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        glTextureParameteri(d, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(d, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }
    const RenderScene& s = gpu.scene();
    glm::vec3 center;
    float radius;
    s.boundingSphere(center, radius);
    glm::vec3 dir = glm::normalize(glm::vec3(s.lights[lightIndex].directionRange));
    glm::vec3 up = std::abs(dir.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    glm::mat4 view = glm::lookAt(center - dir * radius * 2.0f, center, up);
    glm::mat4 proj = glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
    m_viewProj = proj * view;
    m_worldTexel = 2.0f * radius / float(size);

    m_fb.bind();
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    // Slope-scaled bias in the rasterizer; the normal offset in the lookup handles the rest.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    m_program.use();
    m_program.set("uViewProj", m_viewProj);
    DrawFilter f;
    f.blended = false;
    int calls = drawScene(gpu, m_program, f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    return calls;
}

void ShadowPass::bindLookup(const ShadowPass* shadow, const gl::Program& program, int shadowLight,
                            const glm::vec3& origin)
{
    program.set("uShadowLight", shadow ? shadowLight : -1);
    program.set("uShadowOrigin", origin);
    if (!shadow)
        return;
    // In double: the float product would round the big translations that cancel here.
    const glm::dmat4 relative = relativeTo(shadow->viewProj(), origin);
    program.set("uShadowViewProjRelative", glm::mat4(relative));
    program.set("uShadowWorldTexel", shadow->worldTexel());
    shadow->depth().bind(5);
}

} // namespace lucent
