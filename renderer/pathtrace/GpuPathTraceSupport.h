#pragma once
// Whether the current GL context can run GpuPathTracer, for callers that offer the GPU backend
// as a choice (the path-trace dock) and must say why it is not there.

#include <string>

namespace lucent {

/// What the current context lacks for GpuPathTracer, in a sentence; empty when nothing: GL 4.5
/// (compute shaders, direct state access), 64-wide work groups and the 16 shader storage
/// blocks the bounce kernel binds. glad must be loaded for the context.
std::string gpuPathTracerMissing();

} // namespace lucent
