# Every third-party dependency is found here, once, and fixed up where Debian's packages need it
# (see docs/ARCHITECTURE.md and the platform notes: each fix-up below was needed on Debian 12).

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test Charts LinguistTools)
find_package(glm REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(meshoptimizer REQUIRED) # EXT_meshopt_compression decoding

# OpenImageIO's exported target names /usr/include/opencv4, which Debian does not ship.
find_package(OpenImageIO REQUIRED)
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_includes)
  list(FILTER _oiio_includes EXCLUDE REGEX "opencv4")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
endif()

# tinygltf: Debian's prebuilt library lacks Draco, so the implementation is compiled in
# app/io/TinyGltfImplementation.cpp against the header only. Draco is linked for it.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATHS /usr/include/stb REQUIRED)
find_package(nlohmann_json REQUIRED)
find_library(DRACO_LIBRARY draco REQUIRED)
find_path(DRACO_INCLUDE_DIR draco/compression/decode.h REQUIRED)
add_library(lucent_tinygltf INTERFACE)
target_include_directories(lucent_tinygltf SYSTEM INTERFACE ${TINYGLTF_INCLUDE_DIR} ${STB_INCLUDE_DIR} ${DRACO_INCLUDE_DIR})
target_link_libraries(lucent_tinygltf INTERFACE nlohmann_json::nlohmann_json ${DRACO_LIBRARY})

# Dear ImGui 1.86 ships no CMake config in Debian.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)

find_program(GLSLANG_VALIDATOR glslangValidator)
find_program(XVFB_RUN xvfb-run)
