add_library(lucent_widgets STATIC
  Aabb.cpp CameraController.cpp ColorButton.cpp Gizmo.cpp InspectorDock.cpp MaterialPanel.cpp
  OutlinerDock.cpp OutlinerModel.cpp Picker.cpp ScreenProjection.cpp SessionSpinBox.cpp
  SurfaceFormat.cpp TransformPanel.cpp Vec3Edit.cpp Viewport.cpp
  PathTraceDisplay.cpp PathTraceDock.cpp PathTraceImageView.cpp PathTraceSession.cpp)
target_sources(lucent_widgets PRIVATE BvhBoxOverlay.cpp BvhDock.cpp BvhInspection.cpp HeatLegend.cpp)
target_sources(lucent_widgets PRIVATE VoxelGridDock.cpp VoxelGridImage.cpp VoxelBoundsHandles.cpp)
target_sources(lucent_widgets PRIVATE TimelineRuler.cpp)
# Help > Memory Report: the renderer's per-subsystem allocations.
target_sources(lucent_widgets PRIVATE MemoryReportDialog.cpp)
# The inspector's Render tab: every render setting, edited through the document.
target_sources(lucent_widgets PRIVATE RenderSettingsPanel.cpp)
# The status bar's optional GL paths (RenderFeatures) of the viewport's renderer.
target_sources(lucent_widgets PRIVATE GlPathsLabel.cpp)
# View > Pass Timings: Dear ImGui over the viewport (Debian's static libimgui with its GL3 backend).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_sources(lucent_widgets PRIVATE PassTimingsOverlay.cpp)
target_link_libraries(lucent_widgets PRIVATE PkgConfig::IMGUI ${CMAKE_DL_LIBS})
target_include_directories(lucent_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_widgets PUBLIC lucent_document Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
                      PRIVATE lucent_warnings)
set_target_properties(lucent_widgets PROPERTIES AUTOMOC ON)
