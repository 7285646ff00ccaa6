# lucent-bench-bvh: our BVH against Embree 3 (a program of its own, so the editor does not link
# Embree). Built only where find_package(embree 3) succeeds (see the top-level CMakeLists.txt).
add_executable(lucent-bench-bvh
  main.cpp BenchRays.cpp BenchReport.cpp BenchRunner.cpp BenchScene.cpp EmbreeBvhBuilder.cpp EmbreeRayTracer.cpp)
target_link_libraries(lucent-bench-bvh PRIVATE lucent_document lucent_renderer embree Threads::Threads lucent_warnings)

# Behaviour, not timing: a run on the built-in scene writes the five records with positive figures.
if(BUILD_TESTING)
  add_test(NAME bench_bvh_smoke
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:lucent-bench-bvh>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bench_bvh_smoke.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckBenchJson.cmake)
  set_tests_properties(bench_bvh_smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 300)
endif()
