#include "GpuPathTraceSupport.h"

#include <glad/gl.h>

#include <algorithm>

namespace lucent {

namespace {
constexpr GLint kStorageBlocks = 16; // bindings 0-15 in pathtrace_bounce.comp
constexpr GLint kGroupSize = 64;     // local_size_x of the per-pixel and per-ray kernels
} // namespace

std::string gpuPathTracerMissing()
{
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string on = std::string(" on ") + (renderer ? renderer : "this GPU");
    if (major < 4 || (major == 4 && minor < 5))
        return "OpenGL " + std::to_string(major) + "." + std::to_string(minor) + on +
               " (compute path tracing needs 4.5)";
    GLint blocks = 0, bindings = 0, invocations = 0, sizeX = 0;
    glGetIntegerv(GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS, &blocks);
    glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &bindings);
    glGetIntegerv(GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS, &invocations);
    glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_SIZE, 0, &sizeX);
    if (blocks < kStorageBlocks || bindings < kStorageBlocks)
        return "only " + std::to_string(std::min(blocks, bindings)) + " shader storage buffers per compute shader" +
               on + " (the path tracer binds " + std::to_string(kStorageBlocks) + ")";
    if (invocations < kGroupSize || sizeX < kGroupSize)
        return "compute work groups of at most " + std::to_string(std::min(invocations, sizeX)) + on +
               " (the path tracer uses " + std::to_string(kGroupSize) + ")";
    return {};
}

} // namespace lucent
