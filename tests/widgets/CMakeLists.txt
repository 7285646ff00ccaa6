# Widget tests (owned by the editor UI work). Tests that create a Viewport need GL: they run under
# Xvfb on the xcb platform (the offscreen platform crashes QOpenGLWidget). The rest run on the
# offscreen platform and need no display.
function(lucent_widget_test name)
  cmake_parse_arguments(arg "GL" "" "" ${ARGN})
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE lucent_app Qt6::Test lucent_warnings)
  target_compile_definitions(${name} PRIVATE LUCENT_SCENES_DIR="${LUCENT_SCENES_DIR}")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  if(arg_GL AND XVFB_RUN)
    add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  elseif(arg_GL)
    message(STATUS "xvfb-run not found: ${name} needs an X display to run")
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb")
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS widgets)
endfunction()

lucent_widget_test(test_widgets_camera CameraControllerTest.cpp)
lucent_widget_test(test_widgets_picker PickerTest.cpp)
lucent_widget_test(test_widgets_gizmo GizmoTest.cpp)
lucent_widget_test(test_widgets_outliner OutlinerModelTest.cpp)
lucent_widget_test(test_widgets_inspector InspectorTest.cpp)
lucent_widget_test(test_widgets_pathtrace PathTraceDockTest.cpp)
# The BVH dock: a Viewport never shown (its scene built on the CPU), so no GL and no display.
lucent_widget_test(test_widgets_bvh BvhDockTest.cpp)
# The dock where the GPU cannot trace: a GL version below 4.5 (Mesa), then no EGL driver at all.
lucent_widget_test(test_widgets_pathtrace_nogpu PathTraceDockNoGpuTest.cpp)
set_tests_properties(test_widgets_pathtrace_nogpu PROPERTIES
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;MESA_GL_VERSION_OVERRIDE=3.3")
add_test(NAME test_widgets_pathtrace_noegl COMMAND test_widgets_pathtrace_nogpu)
set_tests_properties(test_widgets_pathtrace_noegl PROPERTIES TIMEOUT 300 LABELS widgets
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json")
lucent_widget_test(test_widgets_mainwindow MainWindowTest.cpp GL)
lucent_widget_test(test_widgets_autosave AutosaveTest.cpp GL)
lucent_widget_test(test_widgets_document_animation DocumentAnimationTest.cpp)
lucent_widget_test(test_widgets_animation_playback AnimationPlaybackTest.cpp GL)
# The timeline dock: keying, scrubbing, key drags, loop and frame rate.
lucent_widget_test(test_widgets_timeline TimelineDockTest.cpp GL)
lucent_widget_test(test_widgets_voxel_grid VoxelGridDockTest.cpp GL)
# The inspector's Render tab and View menu switches: render settings edited through the document.
lucent_widget_test(test_widgets_render_settings RenderSettingsPanelTest.cpp GL)
# Help > Memory Report over a live viewport (GL).
lucent_widget_test(test_widgets_memory_report MemoryReportDialogTest.cpp GL)
lucent_widget_test(test_translations TranslationTest.cpp)
# Video export from the editor: VideoExportJob runs the lucent executable as its exporter.
lucent_widget_test(test_widgets_video_export VideoExportTest.cpp ../io/GltfWriterForTests.cpp GL)
target_compile_definitions(test_widgets_video_export PRIVATE LUCENT_BINARY="$<TARGET_FILE:lucent>")
target_include_directories(test_widgets_video_export PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_widgets_video_export PRIVATE lucent_export)
add_dependencies(test_widgets_video_export lucent)
# The Charts dock: QualityBenchJob runs `lucent bench quality` on the scene through the viewport's view.
lucent_widget_test(test_widgets_charts ChartsDockTest.cpp GL)
target_compile_definitions(test_widgets_charts PRIVATE LUCENT_BINARY="$<TARGET_FILE:lucent>")
add_dependencies(test_widgets_charts lucent)
# View > Pass Timings: the Dear ImGui window changes its corner only, and the action is remembered.
lucent_widget_test(test_widgets_pass_timings PassTimingsOverlayTest.cpp GL)
