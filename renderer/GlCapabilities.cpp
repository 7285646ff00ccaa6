#include "GlCapabilities.h"

#include <glad/gl.h>

namespace lucent {

GlCapabilities GlCapabilities::probe()
{
    GlCapabilities c;
    auto str = [](GLenum e) {
        const char* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "");
    };
    c.version = str(GL_VERSION);
    c.renderer = str(GL_RENDERER);
    c.vendor = str(GL_VENDOR);
    c.khrDebug = GLAD_GL_KHR_debug;
    c.bindlessTexture = GLAD_GL_ARB_bindless_texture;
    c.shaderSubgroup = GLAD_GL_KHR_shader_subgroup;
    c.conservativeRaster = GLAD_GL_NV_conservative_raster;
    c.atomicFp16Vector = GLAD_GL_NV_shader_atomic_fp16_vector;
    c.viewportLayerArray = GLAD_GL_ARB_shader_viewport_layer_array;
    c.drawParameters = GLAD_GL_ARB_shader_draw_parameters;
    c.indirectParameters = GLAD_GL_ARB_indirect_parameters;
    c.meshShader = GLAD_GL_NV_mesh_shader;
    c.shadingRateImage = GLAD_GL_NV_shading_rate_image;
    c.anisotropicFilter = GLAD_GL_ARB_texture_filter_anisotropic || GLAD_GL_EXT_texture_filter_anisotropic;
    if (c.anisotropicFilter)
        glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &c.maxAnisotropy);
    for (const char* software : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
        c.softwareRasterizer = c.softwareRasterizer || c.renderer.find(software) != std::string::npos;
    return c;
}

} // namespace lucent
