#include "ShadowCubePass.h"

#include "DrawList.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace lucent {

ShadowCubePass::ShadowCubePass(const std::filesystem::path& root, bool layered)
    : m_program(gl::Program::graphics(root, "mesh.vert", "shadow_cube.frag")), m_fb(gl::createFramebuffer())
{
    if (layered) {
        m_layeredProgram = gl::Program::graphics(root, "mesh.vert", "shadow_cube.frag", "#define CUBE_LAYERED 1");
        m_layered = true;
    }
}

int ShadowCubePass::render(const GpuScene& gpu, int size)
{
    const RenderScene& s = gpu.scene();
    m_count = 0;
    for (std::size_t i = 0; i < s.lights.size() && m_count < kMaxLights; ++i) {
        const int type = int(s.lights[i].positionType.w);
        if (type == LIGHT_POINT || type == LIGHT_SPOT)
            m_lights[m_count++] = int(i);
    }
    if (m_count == 0) {
        // No point or spot light (left): no cubes kept for one.
        m_cubes = gl::Texture();
        m_allocated = 0;
        return 0;
    }
    if (m_size != size || m_cubes.id() == 0 || m_allocated != m_count) {
        m_cubes.createCubeArray(GL_DEPTH_COMPONENT32F, size, m_count);
        glTextureParameteri(m_cubes.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTextureParameteri(m_cubes.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        m_size = size;
        m_allocated = m_count;
    }
    glm::vec3 lo, hi;
    s.worldBounds(lo, hi);
    glNamedFramebufferDrawBuffer(m_fb.id(), GL_NONE);
    glBindFramebuffer(GL_FRAMEBUFFER, m_fb.id());
    glViewport(0, 0, size, size);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    const gl::Program& program = m_layered ? m_layeredProgram : m_program;
    program.use();
    // The GL cube-map faces: +x, -x, +y, -y, +z, -z with their conventional up vectors.
    const glm::vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    DrawFilter opaque;
    opaque.blended = false;
    int calls = 0;
    for (int k = 0; k < m_count; ++k) {
        const auto& light = s.lights[m_lights[k]];
        const glm::vec3 p(light.positionType);
        // Far enough for the whole scene (or the light's range, which ends its light anyway).
        float far = glm::length(glm::max(glm::abs(lo - p), glm::abs(hi - p))) * 1.01f + 1e-3f;
        if (light.directionRange.w > 0.0f)
            far = std::min(far, light.directionRange.w);
        if (!(far > 0.0f) || !std::isfinite(far))
            far = 1.0f;
        m_far[k] = far;
        const float nearPlane = std::max(far * 1e-4f, 1e-4f);
        const glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, nearPlane, far);
        program.set("uLightPosition", p);
        program.set("uFar", far);
        if (m_layered) {
            // All six faces in one instanced draw: the whole array attached, the shader picks
            // the layer.
            if (k == 0) {
                glNamedFramebufferTexture(m_fb.id(), GL_DEPTH_ATTACHMENT, m_cubes.id(), 0);
                const float one = 1.0f;
                glClearNamedFramebufferfv(m_fb.id(), GL_DEPTH, 0, &one);
            }
            glm::mat4 faces[6];
            for (int face = 0; face < 6; ++face)
                faces[face] = proj * glm::lookAt(p, p + dirs[face], ups[face]);
            glUniformMatrix4fv(program.location("uFaceViewProj"), 6, GL_FALSE, &faces[0][0][0]);
            program.set("uCubeBase", 6 * k);
            DrawFilter layered = opaque;
            layered.instances = 6;
            calls += drawScene(gpu, program, layered);
            continue;
        }
        for (int face = 0; face < 6; ++face) {
            glNamedFramebufferTextureLayer(m_fb.id(), GL_DEPTH_ATTACHMENT, m_cubes.id(), 0, 6 * k + face);
            const float one = 1.0f;
            glClearNamedFramebufferfv(m_fb.id(), GL_DEPTH, 0, &one);
            program.set("uViewProj", proj * glm::lookAt(p, p + dirs[face], ups[face]));
            calls += drawScene(gpu, program, opaque);
        }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return calls;
}

void ShadowCubePass::bindLookup(const ShadowCubePass* pass, const gl::Program& program)
{
    const int count = pass ? pass->m_count : 0;
    program.set("uPointShadowCount", count);
    if (count == 0)
        return;
    for (int k = 0; k < count; ++k) {
        const std::string i = "[" + std::to_string(k) + "]";
        program.set(("uPointShadowLight" + i).c_str(), pass->m_lights[k]);
        program.set(("uPointShadowFar" + i).c_str(), pass->m_far[k]);
    }
    pass->m_cubes.bind(kUnit);
}

} // namespace lucent
