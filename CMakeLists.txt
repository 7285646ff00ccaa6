cmake_minimum_required(VERSION 3.25)
project(Lucent VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/Dependencies.cmake)
include(cmake/Glad.cmake)

# LUCENT_FUZZ (clang): every target gets ASan, UBSan and libFuzzer coverage, and tests/fuzz builds
# the fuzzers (scripts/fuzz.sh). Set here, before any target, so the importer is instrumented.
option(LUCENT_FUZZ "Build the libFuzzer targets (clang, ASan, UBSan)" OFF)
if(LUCENT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LUCENT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(lucent_warnings INTERFACE)
target_compile_options(lucent_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

add_subdirectory(renderer)
add_subdirectory(app)
add_subdirectory(widgets)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# The BVH benchmark against Embree 3 (bench/README.md): only where Embree is installed.
find_package(embree 3 CONFIG QUIET)
if(embree_FOUND)
  add_subdirectory(bench)
else()
  message(STATUS "Embree 3 not found: lucent-bench-bvh is not built")
endif()
