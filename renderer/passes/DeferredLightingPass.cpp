#include "DeferredLightingPass.h"

#include "ShadowCubePass.h"
#include "pathtrace/GpuSceneBvh.h"

#include "CameraRelative.h"

namespace lucent {

DeferredLightingPass::DeferredLightingPass(const std::filesystem::path& root)
    : m_mapped(gl::Program::compute(root, "deferred_lighting.comp")),
      m_rayTraced(gl::Program::compute(root, "deferred_lighting.comp", "#define RAY_TRACED_SHADOWS 1"))
{
}

void DeferredLightingPass::bindShadows(const gl::Program& program, const LightingInputs& in)
{
    if (in.shadowBvh) {
        in.shadowBvh->bind(2);
        program.set("uSceneRadius", in.sceneRadius);
        return;
    }
    ShadowPass::bindLookup(in.shadow, program, in.shadowLight, in.cameraPos);
    ShadowCubePass::bindLookup(in.pointShadows, program);
}

void DeferredLightingPass::render(const GbufferPass& gbuffer, const GpuScene& gpu, const LightingInputs& in) const
{
    const gl::Framebuffer& fb = gbuffer.target();
    const RenderScene& s = gpu.scene();
    const gl::Program& p = in.shadowBvh ? m_rayTraced : m_mapped;
    // The G-buffer was written as render targets and is read as textures.
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    p.use();
    // In double: viewProj holds the camera's position in big terms that cancel for nearby points.
    const glm::dmat4 relative = relativeTo(in.viewProj, in.cameraPos);
    p.set("uInvViewProjRelative", glm::mat4(glm::inverse(relative)));
    p.set("uCameraPos", in.cameraPos);
    glUniform2i(p.location("uSize"), fb.width(), fb.height());
    p.set("uSkyAmbient", in.skyAmbient.value_or(s.skyAmbient));
    p.set("uGroundAmbient", s.groundAmbient);
    p.set("uAmbient", in.ambient ? 1 : 0);
    p.set("uLightCount", int(s.lights.size()));
    gpu.lights().bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    bindShadows(p, in);
    fb.depth().bind(8);
    for (int i = GbufferPass::NormalRoughness; i < GbufferPass::AttachmentCount; ++i)
        fb.color(i).bind(GLuint(8 + i));
    glBindImageTexture(0, fb.color(GbufferPass::Color).id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glDispatchCompute(GLuint((fb.width() + 7) / 8), GLuint((fb.height() + 7) / 8), 1);
    glMemoryBarrier(GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

} // namespace lucent
