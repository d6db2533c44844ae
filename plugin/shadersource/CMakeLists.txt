# The project's GLSL (shaders/*.glsl) compiled into a library, with a loader that can read the
# files from $OSGRT_SHADER_DIR instead.
include(EmbedShaders.cmake)

file(GLOB shader_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/*.glsl")
set(embedded_source "${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp")
osgrt_embed_shaders(OUTPUT "${embedded_source}" FUNCTION embeddedShaders FILES ${shader_files})

add_library(osgrt_shadersource STATIC
  ShaderIncludes.cpp
  ShaderSource.cpp
  "${embedded_source}")
add_library(osgRaytrace::shadersource ALIAS osgrt_shadersource)

# Consumers include "shadersource/ShaderSource.h".
target_include_directories(osgrt_shadersource PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(osgrt_shadersource PUBLIC osgRaytrace::osg)
# Linked into the osgdb_raytrace plugin, a shared module.
set_target_properties(osgrt_shadersource PROPERTIES POSITION_INDEPENDENT_CODE ON)
