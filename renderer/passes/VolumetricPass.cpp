#include "VolumetricPass.h"

#include "GpuScene.h"
#include "ShadowCubePass.h"
#include "ShadowPass.h"

#include "CameraRelative.h"

#include <algorithm>

namespace lucent {

VolumetricPass::VolumetricPass(const std::filesystem::path& root) : m_program(gl::Program::compute(root, "volumetric.comp")) {}

void VolumetricPass::render(const GbufferPass& gbuffer, const GpuScene& gpu, const glm::mat4& viewProj,
                            const glm::vec3& cameraPos, const ShadowPass* shadow, int shadowLight,
                            const ShadowCubePass* pointShadows, float density, float anisotropy, float maxDistance)
{
    const RenderScene& scene = gpu.scene();
    // The sun: the shadow map's light, else the first directional light, else none.
    int sun = shadow ? shadowLight : -1;
    for (std::size_t i = 0; sun < 0 && i < scene.lights.size(); ++i)
        if (int(scene.lights[i].positionType.w) == LIGHT_DIRECTIONAL)
            sun = int(i);
    glm::vec3 sunDir(0.0f, 1.0f, 0.0f), irradiance(0.0f);
    if (sun >= 0) {
        sunDir = -glm::normalize(glm::vec3(scene.lights[std::size_t(sun)].directionRange));
        irradiance = glm::vec3(scene.lights[std::size_t(sun)].colorIntensity);
    }
    const gl::Framebuffer& fb = gbuffer.target();
    // In double: both matrices hold the camera's position in big terms that cancel nearby.
    const glm::dmat4 relative = relativeTo(viewProj, cameraPos);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_program.use();
    m_program.set("uInvViewProjRelative", glm::mat4(glm::inverse(relative)));
    glUniform2i(m_program.location("uSize"), fb.width(), fb.height());
    m_program.set("uDensity", std::max(density, 0.0f));
    m_program.set("uAnisotropy", std::clamp(anisotropy, -0.95f, 0.95f));
    m_program.set("uMaxDistance", std::max(maxDistance, 1e-3f));
    m_program.set("uSunDir", sunDir);
    m_program.set("uSunIrradiance", irradiance);
    m_program.set("uSkyAmbient", scene.skyAmbient);
    m_program.set("uCameraPos", cameraPos);
    m_program.set("uLightCount", int(scene.lights.size()));
    gpu.lights().bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    ShadowCubePass::bindLookup(pointShadows, m_program);
    const bool shadowed = shadow && sun == shadowLight && shadow->depth().id() != 0;
    m_program.set("uSunShadowed", shadowed ? 1 : 0);
    if (shadowed) {
        m_program.set("uShadowViewProjRelative", glm::mat4(relativeTo(shadow->viewProj(), cameraPos)));
        shadow->depth().bind(5);
    }
    fb.depth().bind(1);
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA16F);
    glDispatchCompute(GLuint((fb.width() + 7) / 8), GLuint((fb.height() + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
