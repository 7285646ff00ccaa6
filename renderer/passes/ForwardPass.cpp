#include "ForwardPass.h"

namespace lucent {

ForwardPass::ForwardPass(const std::filesystem::path& root)
    : m_mapped(gl::Program::graphics(root, "mesh.vert", "forward.frag")),
      m_rayTraced(gl::Program::graphics(root, "mesh.vert", "forward.frag", "#define RAY_TRACED_SHADOWS 1"))
{
}

void ForwardPass::useShading(const gl::Program& p, const GpuScene& gpu, const LightingInputs& in)
{
    const RenderScene& s = gpu.scene();
    p.use();
    p.set("uViewProj", in.viewProj);
    p.set("uTextureLodBias", in.textureLodBias);
    p.set("uCameraPos", in.cameraPos);
    p.set("uSkyAmbient", in.skyAmbient.value_or(s.skyAmbient));
    p.set("uGroundAmbient", s.groundAmbient);
    p.set("uLightCount", int(s.lights.size()));
    gpu.lights().bindBase(GL_SHADER_STORAGE_BUFFER, 1);
    DeferredLightingPass::bindShadows(p, in);
}

int ForwardPass::renderBlended(const GpuScene& gpu, const GbufferPass& target, const LightingInputs& in,
                               const DrawFilter& filter, long long* triangles)
{
    const gl::Program& p = in.shadowBvh ? m_rayTraced : m_mapped;
    target.target().bind();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    useShading(p, gpu, in);
    DrawFilter blended = filter;
    blended.opaque = false;
    blended.blended = true;
    const glm::vec3 from = in.cameraPos;
    int calls = drawScene(gpu, p, blended, triangles, &from);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    return calls;
}

} // namespace lucent
