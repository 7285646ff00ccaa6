add_library(lucent_renderer STATIC
  GlCapabilities.cpp ImageFile.cpp Renderer.cpp RenderFeatures.cpp ShaderRoot.cpp
  context/EglContext.cpp
  bvh/BvhStatistics.cpp bvh/ConvexPolygon.cpp
  gl/Buffer.cpp gl/Framebuffer.cpp gl/GlHandle.cpp gl/Program.cpp gl/ShaderSource.cpp gl/Texture.cpp
  passes/DrawList.cpp passes/ForwardPass.cpp passes/GbufferPass.cpp passes/DeferredLightingPass.cpp passes/GpuScene.cpp passes/OverlayPass.cpp
  passes/ShadowPass.cpp passes/TonemapPass.cpp passes/BloomPass.cpp passes/SsaoPass.cpp passes/TaaPass.cpp passes/SsrPass.cpp passes/AtmospherePass.cpp passes/VolumetricPass.cpp
  passes/VoxelGridLayout.cpp passes/VoxelizePass.cpp passes/ConeTracePass.cpp passes/ShadowCubePass.cpp
  scene/RenderScene.cpp scene/RenderSceneShapes.cpp scene/AtmosphereSky.cpp
  bvh/BinnedSahBuilder.cpp bvh/BvhBuilder.cpp bvh/BvhBuildTree.cpp bvh/BvhReinsertionOptimizer.cpp bvh/BvhTraversal.cpp bvh/RadixSort.cpp
  bvh/SweepSahBuilder.cpp bvh/TrianglePreSplitter.cpp)
add_library(lucent::renderer ALIAS lucent_renderer)
# Order-independent transparency: blended surfaces into per-pixel layers, resolved in compute.
target_sources(lucent_renderer PRIVATE passes/OitPass.cpp)
# Sphere collision for the fly camera, over the scene BVH.
target_sources(lucent_renderer PRIVATE bvh/SceneCollider.cpp)
# GPU ray queries over the same trees (the path tracer's intersection kernel).
target_sources(lucent_renderer PRIVATE passes/BvhTracePass.cpp)
# The same over the scene BVH (TLAS and BLASes in one set of buffers).
target_sources(lucent_renderer PRIVATE pathtrace/GpuSceneBvh.cpp passes/SceneTracePass.cpp)
# The path tracer's GPU backend: a compute wavefront over the same scene and BSDF.
target_sources(lucent_renderer PRIVATE pathtrace/GpuPathTracer.cpp)
# Scene BVH (a BLAS per mesh, a TLAS over instances), the CPU refit and the GL compute refit.
target_sources(lucent_renderer PRIVATE bvh/BvhRefit.cpp bvh/SceneBvh.cpp passes/BvhRefitPass.cpp)
# The CPU traversal's wide layout (4-wide SSE2, 8-wide AVX2), collapsed from the binary tree.
target_sources(lucent_renderer PRIVATE bvh/WideBvhBuilder.cpp bvh/WideBvhTraversal.cpp)
# Denoising: the built-in edge-avoiding filter; OIDN loaded at run time (library or oidnDenoise).
target_sources(lucent_renderer PRIVATE denoise/DenoiseImage.cpp denoise/EdgeAvoidingDenoiser.cpp denoise/PfmFile.cpp
               denoise/Denoiser.cpp denoise/OidnDenoiser.cpp denoise/OidnExecutable.cpp denoise/OidnLibrary.cpp)
target_link_libraries(lucent_renderer PRIVATE ${CMAKE_DL_LIBS})
# The path tracer's CPU backend (shared BSDF and sampling code in shaders/shared).
target_sources(lucent_renderer PRIVATE pathtrace/CpuPathTracer.cpp pathtrace/Film.cpp pathtrace/FilmFile.cpp pathtrace/PathTraceScene.cpp)
target_include_directories(lucent_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/scene
                                                  ${PROJECT_SOURCE_DIR}/shaders/shared)
target_compile_definitions(lucent_renderer PUBLIC GLM_ENABLE_EXPERIMENTAL
                           LUCENT_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(lucent_renderer PUBLIC lucent_glad glm::glm OpenGL::EGL OpenImageIO::OpenImageIO
                      PRIVATE lucent_warnings)
set_target_properties(lucent_renderer PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The path tracer's HDR environment: equirectangular, importance sampled (arithmetic shared with GLSL).
target_sources(lucent_renderer PRIVATE pathtrace/EnvironmentMap.cpp)
# Whether a context can run the GPU path tracer (the dock's backend choice).
target_sources(lucent_renderer PRIVATE pathtrace/GpuPathTraceSupport.cpp)
# Per-subsystem memory figures summed from the renderer's allocations (lucent info --memory).
target_sources(lucent_renderer PRIVATE MemoryReport.cpp)
# Culling on the GPU: a draw table culled into indirect commands that drawScene draws through, one
# multi-draw per batch; Hi-Z occlusion culling against a depth pyramid.
target_sources(lucent_renderer PRIVATE passes/CullPass.cpp passes/HiZPass.cpp gl/BufferTexture.cpp)
# Image error metrics against a reference (RMSE, relative MSE, SSIM, FLIP) for the quality bench.
target_sources(lucent_renderer PRIVATE metrics/DisplayImage.cpp metrics/Flip.cpp metrics/ImageMetrics.cpp
               metrics/ImageView.cpp metrics/Plane.cpp metrics/Ssim.cpp)
# The stability suite (#8): scenes built to break each method, measured, with bounds (docs/STABILITY.md).
target_sources(lucent_renderer PRIVATE stability/MethodRenderer.cpp stability/StabilityCase.cpp stability/StabilitySupport.cpp
               stability/LightTransportCases.cpp stability/GeometryCases.cpp stability/StabilityReport.cpp
               stability/StabilityBounds.cpp)
# Per-pass GPU timings (GL_TIME_ELAPSED ring, CPU fallback): the viewport overlay and `lucent bench frame`.
target_sources(lucent_renderer PRIVATE gl/GpuTimer.cpp)
