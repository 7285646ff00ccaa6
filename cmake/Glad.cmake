# glad2 generates the GL 4.5 core loader with every optional extension the renderer probes.
# Generated at build time into the build tree; no generated code is committed.
find_program(GLAD_EXECUTABLE glad PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GLAD_EXECUTABLE)
  find_program(GLAD_EXECUTABLE glad REQUIRED)
endif()

set(LUCENT_GL_EXTENSIONS
  GL_KHR_debug GL_ARB_bindless_texture GL_KHR_shader_subgroup GL_NV_conservative_raster
  GL_NV_shader_atomic_fp16_vector GL_ARB_shader_viewport_layer_array GL_ARB_shader_draw_parameters
  GL_ARB_indirect_parameters GL_NV_mesh_shader GL_NV_shader_atomic_float GL_ARB_shader_ballot
  GL_ARB_gpu_shader_int64 GL_NV_shading_rate_image GL_EXT_texture_filter_anisotropic
  GL_ARB_texture_filter_anisotropic GL_INTEL_conservative_rasterization GL_NV_gpu_shader5
  GL_ARB_fragment_shader_interlock GL_ARB_sparse_texture)
list(JOIN LUCENT_GL_EXTENSIONS "," _glad_ext)

set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=4.5 --extensions ${_glad_ext}
          --out-path ${GLAD_OUT} c
  COMMENT "Generating the GL 4.5 loader with glad"
  VERBATIM)
add_library(lucent_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(lucent_glad SYSTEM PUBLIC ${GLAD_OUT}/include)
set_target_properties(lucent_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
