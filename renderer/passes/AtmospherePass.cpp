#include "AtmospherePass.h"

#include "CameraRelative.h"
#include "scene/AtmosphereSky.h"

namespace lucent {

AtmospherePass::AtmospherePass(const std::filesystem::path& root)
    : m_lutProgram(gl::Program::compute(root, "atmosphere_lut.comp")),
      m_skyProgram(gl::Program::compute(root, "atmosphere_sky.comp"))
{
}

glm::vec3 AtmospherePass::ambientSky(const RenderScene& scene)
{
    glm::vec3 sunDir, irradiance;
    AtmosphereSky::sun(scene, &sunDir, &irradiance);
    if (sunDir != m_ambientSun || irradiance != m_ambientIrradiance) {
        m_ambient = AtmosphereSky::ambientSky(scene);
        m_ambientSun = sunDir;
        m_ambientIrradiance = irradiance;
    }
    return m_ambient;
}

void AtmospherePass::render(const GbufferPass& gbuffer, const RenderScene& scene, const glm::mat4& viewProj,
                            const glm::vec3& cameraPos)
{
    glm::vec3 sunDir, irradiance;
    AtmosphereSky::sun(scene, &sunDir, &irradiance);
    if (m_lut.id() == 0 || sunDir != m_lutSun || irradiance != m_lutIrradiance) {
        if (m_lut.id() == 0) {
            m_lut.create2D(GL_RGBA16F, kLutWidth, kLutHeight, 1);
            m_lut.setFilter(GL_LINEAR, GL_LINEAR);
            m_lut.setWrap(GL_REPEAT, GL_CLAMP_TO_EDGE); // azimuth wraps around, elevation ends
        }
        m_lutProgram.use();
        m_lutProgram.set("uSunDir", sunDir);
        m_lutProgram.set("uSunRadiance", irradiance * AtmosphereSky::kRadianceScale);
        glBindImageTexture(0, m_lut.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        glDispatchCompute(GLuint((kLutWidth + 7) / 8), GLuint((kLutHeight + 7) / 8), 1);
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
        m_lutSun = sunDir;
        m_lutIrradiance = irradiance;
    }
    const gl::Framebuffer& fb = gbuffer.target();
    const glm::dmat4 relative = relativeTo(viewProj, cameraPos);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    m_skyProgram.use();
    m_skyProgram.set("uInvViewProjRelative", glm::mat4(glm::inverse(relative)));
    glUniform2i(m_skyProgram.location("uSize"), fb.width(), fb.height());
    m_skyProgram.set("uSunDir", sunDir);
    m_skyProgram.set("uGround", scene.groundAmbient);
    fb.depth().bind(1);
    m_lut.bind(2);
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glDispatchCompute(GLuint((fb.width() + 7) / 8), GLuint((fb.height() + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
