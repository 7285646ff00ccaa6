# lucent_document: the Document, its commands, and file import/export.
add_library(lucent_document STATIC
  document/Document.cpp document/Scene.cpp document/RenderSceneBuilder.cpp document/DefaultScene.cpp document/MeshShapes.cpp document/SceneInfo.cpp document/AnimationEvaluator.cpp
  document/CameraTrack.cpp
  commands/CommandIds.cpp commands/RenameNodeCommand.cpp commands/SetTransformCommand.cpp
  commands/ReparentNodeCommand.cpp commands/DeleteNodeCommand.cpp commands/DuplicateNodeCommand.cpp
  commands/SetMaterialFactorCommand.cpp
  commands/SetVoxelGridCommand.cpp commands/RecordCameraPathCommand.cpp commands/EditCameraTrackCommand.cpp
  commands/SetRenderSettingsCommand.cpp
  io/AtomicFile.cpp io/GltfImporter.cpp io/GltfExporter.cpp io/SceneFileAccess.cpp io/AccessorReader.cpp
  io/TinyGltfImplementation.cpp io/ImageDecoder.cpp io/ConfinedIOSystem.cpp
  io/AssimpImporter.cpp io/SceneImporter.cpp io/TangentGenerator.cpp io/GltfConformance.cpp
  io/MeshoptDecoder.cpp io/GlbContainer.cpp io/SceneImages.cpp io/EditorStateJson.cpp io/CameraTrackJson.cpp io/GltfPreflight.cpp)
target_include_directories(lucent_document PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_document PUBLIC Qt6::Core Qt6::Gui lucent_renderer glm::glm
                      PRIVATE lucent_tinygltf assimp::assimp meshoptimizer::meshoptimizer lucent_warnings)
set_target_properties(lucent_document PROPERTIES AUTOMOC ON)

# lucent_export: H.264/MP4 video writing and reading through FFmpeg (found by pkg-config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(lucent_export STATIC export/VideoEncoder.cpp export/VideoReader.cpp)
target_include_directories(lucent_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_export PRIVATE PkgConfig::FFMPEG lucent_warnings)

# lucent_app: the main window and the headless subcommands; the executable is a thin main().
include(${CMAKE_CURRENT_SOURCE_DIR}/MainWindowSources.cmake)
add_library(lucent_app STATIC
  cli/CommandLine.cpp cli/RenderCommand.cpp cli/InfoCommand.cpp cli/GpuInfoCommand.cpp cli/BenchCommand.cpp cli/BvhStatsCommand.cpp cli/RasterBenchCommand.cpp cli/HeadlessRender.cpp cli/PathTraceRender.cpp cli/SceneArgument.cpp
  cli/MemoryReportCommand.cpp
  cli/VideoCommand.cpp export/SceneFrameRenderer.cpp
  cli/QualityBenchCommand.cpp quality/QualityJson.cpp cli/StabilityCommand.cpp
  quality/QualityChart.cpp cli/ChartCommand.cpp
  ${LUCENT_MAINWINDOW_SOURCES})
target_include_directories(lucent_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_app PUBLIC lucent_document lucent_widgets Qt6::Widgets PRIVATE lucent_warnings)
target_link_libraries(lucent_app PRIVATE lucent_export)
# The quality bench's error-against-time chart (PNG and the editor's Charts dock).
target_link_libraries(lucent_app PUBLIC Qt6::Charts)
set_target_properties(lucent_app PROPERTIES AUTOMOC ON AUTORCC ON)

# lucent bench frame: the frame's passes timed (Renderer::passTimings).
target_sources(lucent_app PRIVATE cli/FrameBenchCommand.cpp)

add_executable(lucent main.cpp)
target_link_libraries(lucent PRIVATE lucent_app lucent_warnings)

# Compiled and embedded as :/i18n/lucent_<lang>.qm (in lucent_app, so the tests see them too);
# EditorMain installs the one for the user's locale.
qt_add_translations(lucent_app TS_FILES ${PROJECT_SOURCE_DIR}/translations/lucent_de.ts)
