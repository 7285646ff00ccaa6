# Sources of the main window part of lucent_app (owned by the editor UI work).
set(LUCENT_MAINWINDOW_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/AnimationControls.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Autosave.cpp
  ${CMAKE_CURRENT_LIST_DIR}/CameraPathRecorder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ChartsDock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/EditorMain.cpp
  ${CMAKE_CURRENT_LIST_DIR}/GltfpackOptimizer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ImageDecodeQueue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MainWindow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ChildProcess.cpp
  ${CMAKE_CURRENT_LIST_DIR}/QualityBenchJob.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RecentFiles.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneLoadTask.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SceneSnapshot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TimelineDock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VideoExportController.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VideoExportDialog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VideoExportJob.cpp)
# The About box and QCoreApplication::applicationVersion() show the project's version.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/EditorMain.cpp PROPERTIES
  COMPILE_DEFINITIONS "LUCENT_VERSION=\"${PROJECT_VERSION}\"")
