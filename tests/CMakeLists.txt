# Qt Test programs, one per area, mirroring the source tree. Renderer tests run on headless EGL
# (no X); widget tests run under Xvfb (see tests/widgets).
set(LUCENT_SCENES_DIR "${PROJECT_SOURCE_DIR}/../shared/scenes" CACHE PATH "Shared glTF test scenes")

function(lucent_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lucent_document Qt6::Test lucent_warnings)
  target_compile_definitions(${name} PRIVATE
    LUCENT_SCENES_DIR="${LUCENT_SCENES_DIR}"
    LUCENT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LUCENT_BINARY="$<TARGET_FILE:lucent>")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 600)
endfunction()

lucent_test(test_commands document/CommandsTest.cpp)
lucent_test(test_render_scene_builder document/RenderSceneBuilderTest.cpp)
lucent_test(test_animation document/AnimationEvaluatorTest.cpp)
# Camera paths: spline through the keys, recording reduction, glTF animation round trip.
lucent_test(test_camera_track document/CameraTrackTest.cpp)
lucent_test(test_gltf_roundtrip io/GltfRoundTripTest.cpp io/GltfWriterForTests.cpp)
lucent_test(test_hostile_files io/HostileFilesTest.cpp io/GltfWriterForTests.cpp)
lucent_test(test_malformed_corpus io/MalformedCorpusTest.cpp)
lucent_test(test_gltf_core_features io/GltfCoreFeaturesTest.cpp io/GltfWriterForTests.cpp)
lucent_test(test_assimp_import io/AssimpImportTest.cpp io/GltfWriterForTests.cpp)
# Bones through Assimp, checked against Assimp's own data (links Assimp directly for that).
lucent_test(test_assimp_skin io/AssimpSkinTest.cpp io/GltfWriterForTests.cpp)
target_link_libraries(test_assimp_skin PRIVATE assimp::assimp)
lucent_test(test_meshopt_import io/MeshoptImportTest.cpp io/GltfWriterForTests.cpp)
find_program(GLTFPACK_PROGRAM gltfpack)
target_compile_definitions(test_meshopt_import PRIVATE LUCENT_GLTFPACK="${GLTFPACK_PROGRAM}")
# Exported files against the Khronos glTF-Validator (npm package in tools/validator, run by node).
lucent_test(test_gltf_validator io/GltfValidatorTest.cpp io/GltfWriterForTests.cpp)
find_program(NODE_PROGRAM node)
target_compile_definitions(test_gltf_validator PRIVATE LUCENT_NODE="${NODE_PROGRAM}"
                           LUCENT_GLTF_VALIDATE="${PROJECT_SOURCE_DIR}/tools/validator/validate.mjs")
lucent_test(test_tangents io/TangentGeneratorTest.cpp)
lucent_test(test_gltf_conformance io/GltfConformanceTest.cpp)
lucent_test(test_image_decoder io/ImageDecoderTest.cpp)
# H.264/MP4 export through FFmpeg: round trip, determinism, refusals, no leftovers.
lucent_test(test_video_encoder export/VideoEncoderTest.cpp)
target_link_libraries(test_video_encoder PRIVATE lucent_export)
# `lucent video`: a clip decoded back, shards assembled into the same bytes, cancel, errors.
lucent_test(test_video_command export/VideoCommandTest.cpp)
target_link_libraries(test_video_command PRIVATE lucent_export)
add_dependencies(test_video_command lucent)
lucent_test(test_cli cli/CliTest.cpp)
add_dependencies(test_cli lucent)
lucent_test(test_cli_render_effects cli/RenderEffectsCliTest.cpp)
add_dependencies(test_cli_render_effects lucent)
# `lucent bench quality --quick` at 64x36: records, cached reference, error behaviour.
lucent_test(test_quality_bench cli/QualityBenchTest.cpp io/GltfWriterForTests.cpp)
target_link_libraries(test_quality_bench PRIVATE lucent_app)
add_dependencies(test_quality_bench lucent)
# The error-against-time chart: series against records, log axes, PNG, `lucent chart quality`.
lucent_test(test_quality_chart cli/QualityChartTest.cpp)
target_link_libraries(test_quality_chart PRIVATE lucent_app)
add_dependencies(test_quality_chart lucent)
lucent_test(test_renderer renderer/RendererTest.cpp)
target_link_libraries(test_renderer PRIVATE lucent_app)
lucent_test(test_bvh_statistics renderer/BvhStatisticsTest.cpp)
target_link_libraries(test_bvh_statistics PRIVATE lucent_renderer)
lucent_test(test_bvh renderer/BvhTest.cpp renderer/BvhTestMeshes.cpp)
target_link_libraries(test_bvh PRIVATE lucent_renderer)
lucent_test(test_scene_bvh renderer/SceneBvhTest.cpp renderer/SceneBvhTestScenes.cpp renderer/BvhTestMeshes.cpp
            io/GltfWriterForTests.cpp)
target_link_libraries(test_scene_bvh PRIVATE lucent_renderer)
lucent_test(test_bvh_reinsertion renderer/BvhReinsertionTest.cpp renderer/BvhTestMeshes.cpp)
target_link_libraries(test_bvh_reinsertion PRIVATE lucent_renderer)
lucent_test(test_gpu_bvh_traversal renderer/GpuBvhTraversalTest.cpp renderer/BvhTestMeshes.cpp)
target_link_libraries(test_gpu_bvh_traversal PRIVATE lucent_renderer)
lucent_test(test_gpu_scene_traversal renderer/GpuSceneTraversalTest.cpp renderer/SceneBvhTestScenes.cpp
            renderer/BvhTestMeshes.cpp)
target_link_libraries(test_gpu_scene_traversal PRIVATE lucent_renderer)
lucent_test(test_scene_collider renderer/SceneColliderTest.cpp)
target_link_libraries(test_scene_collider PRIVATE lucent_renderer)
lucent_test(test_denoiser renderer/DenoiserTest.cpp renderer/DenoiserTestImages.cpp)
target_link_libraries(test_denoiser PRIVATE lucent_renderer)
# Error against a converged reference before and after denoising, on the Cornell box.
lucent_test(test_denoise_accuracy renderer/DenoiseAccuracyTest.cpp)
target_link_libraries(test_denoise_accuracy PRIVATE lucent_renderer)
lucent_test(test_oidn_denoiser renderer/OidnDenoiserTest.cpp renderer/FakeOidnTool.cpp renderer/DenoiserTestImages.cpp)
target_link_libraries(test_oidn_denoiser PRIVATE lucent_renderer)
# Stand-ins for libOpenImageDenoise (OIDN 1 and OIDN 2 names) so the dlopen route runs without OIDN.
foreach(api 1 2)
  add_library(fake_oidn${api} MODULE renderer/FakeOidnLibrary.cpp)
  target_compile_definitions(fake_oidn${api} PRIVATE FAKE_OIDN_API=${api})
  target_compile_definitions(test_oidn_denoiser PRIVATE LUCENT_FAKE_OIDN${api}="$<TARGET_FILE:fake_oidn${api}>")
  add_dependencies(test_oidn_denoiser fake_oidn${api})
endforeach()
lucent_test(test_shaders renderer/ShaderSourceTest.cpp)
target_link_libraries(test_shaders PRIVATE Qt6::Core)
target_compile_definitions(test_shaders PRIVATE LUCENT_GLSLANG="${GLSLANG_VALIDATOR}")

# Path tracer accuracy (furnaces, analytic light, convergence, determinism, shared scenes, GLSL).
lucent_test(test_path_tracer renderer/PathTracerTest.cpp renderer/PathTracerTestScenes.cpp)
target_link_libraries(test_path_tracer PRIVATE lucent_renderer)
target_compile_definitions(test_path_tracer PRIVATE LUCENT_GLSLANG="${GLSLANG_VALIDATOR}"
                           LUCENT_SHARED_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders/shared")
add_dependencies(test_path_tracer lucent)
# VXGI: voxelization, mips, cone tracing against analytic and path-traced answers (llvmpipe).
lucent_test(test_vxgi renderer/VxgiTest.cpp renderer/PathTracerTestScenes.cpp)
target_link_libraries(test_vxgi PRIVATE lucent_renderer)
# Bloom: the glow around a bright light, nothing far away, the threshold, the chain's memory.
lucent_test(test_bloom renderer/BloomTest.cpp)
target_link_libraries(test_bloom PRIVATE lucent_renderer)
lucent_test(test_ssao renderer/SsaoTest.cpp)
target_link_libraries(test_ssao PRIVATE lucent_renderer)
lucent_test(test_taa renderer/TaaTest.cpp)
target_link_libraries(test_taa PRIVATE lucent_renderer)
lucent_test(test_ssr renderer/SsrTest.cpp)
target_link_libraries(test_ssr PRIVATE lucent_renderer)
lucent_test(test_atmosphere renderer/AtmosphereTest.cpp renderer/PathTracerTestScenes.cpp)
target_link_libraries(test_atmosphere PRIVATE lucent_renderer)
lucent_test(test_volumetric renderer/VolumetricTest.cpp)
target_link_libraries(test_volumetric PRIVATE lucent_renderer)
# Order-independent transparency: any draw order, crossing surfaces, more layers than are kept.
lucent_test(test_oit renderer/OitTest.cpp)
target_link_libraries(test_oit PRIVATE lucent_renderer)
lucent_test(test_render_features renderer/RenderFeaturesTest.cpp)
target_link_libraries(test_render_features PRIVATE lucent_renderer)
# The stability suite: scenes built to break each method, every stated bound asserted (docs/STABILITY.md).
lucent_test(test_stability renderer/StabilityTest.cpp)
target_link_libraries(test_stability PRIVATE lucent_renderer)
target_compile_definitions(test_stability PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The GPU backend against the CPU one (llvmpipe in CI).
lucent_test(test_gpu_path_tracer renderer/GpuPathTracerTest.cpp renderer/PathTracerTestScenes.cpp
            renderer/VolumeTestScenes.cpp)
target_link_libraries(test_gpu_path_tracer PRIVATE lucent_renderer)
add_dependencies(test_gpu_path_tracer lucent)
# KHR_materials_volume: Beer-Lambert absorption, nested media, thin-walled transmission (CPU).
lucent_test(test_path_tracer_volume renderer/VolumeTest.cpp renderer/PathTracerTestScenes.cpp renderer/VolumeTestScenes.cpp)
target_link_libraries(test_path_tracer_volume PRIVATE lucent_renderer)
# The importance-sampled HDR environment (and its shared GLSL half on the EGL context).
lucent_test(test_environment_map renderer/EnvironmentMapTest.cpp renderer/PathTracerTestScenes.cpp)
target_link_libraries(test_environment_map PRIVATE lucent_renderer)
target_compile_definitions(test_environment_map PRIVATE LUCENT_SHARED_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders/shared")
add_dependencies(test_environment_map lucent)
# The traversal heat AOV on both backends.
lucent_test(test_traversal_heat renderer/TraversalHeatTest.cpp renderer/PathTracerTestScenes.cpp)
target_link_libraries(test_traversal_heat PRIVATE lucent_renderer)
add_dependencies(test_traversal_heat lucent)
# GPU frustum culling: the compute pass against a double-precision reference, culled indirect
# draws against direct ones (llvmpipe in CI).
lucent_test(test_frustum_cull renderer/FrustumCullTest.cpp)
target_link_libraries(test_frustum_cull PRIVATE lucent_renderer)
# Hi-Z occlusion culling in two phases and the multi-draw batches: images unchanged bit for bit,
# hidden draws dropped, uncovered ones drawn the same frame, the pyramid against a CPU reference.
lucent_test(test_occlusion_cull renderer/OcclusionCullTest.cpp)
target_link_libraries(test_occlusion_cull PRIVATE lucent_renderer)
# The per-subsystem memory report against independently worked sizes, and lucent info --memory.
lucent_test(test_memory_report renderer/MemoryReportTest.cpp)
target_link_libraries(test_memory_report PRIVATE lucent_renderer)
add_dependencies(test_memory_report lucent)
# Image error metrics (RMSE, relative MSE, SSIM, FLIP) against hand-worked values and their expected behaviour.
lucent_test(test_image_metrics renderer/ImageMetricsTest.cpp renderer/FlipDirectEvaluation.cpp)
# Per-pass timings: every pass named, finite, more pixels slower, editor reads lag, CPU fallback.
lucent_test(test_pass_timings renderer/PassTimingsTest.cpp)
target_link_libraries(test_pass_timings PRIVATE lucent_renderer)

add_subdirectory(widgets)
if(LUCENT_FUZZ)
  add_subdirectory(fuzz)
endif()
