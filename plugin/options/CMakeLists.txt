# The pseudo-loader's options: parsing of depth=, mode=, method=, accel=, reflect=, debug=,
# disable=, floor=, stats, for the plugin and every tool that reads the same option string. The
# first stage of all: it depends on nothing else of the project.
add_library(osgrt_options STATIC Coefficient.cpp FileNameParameters.cpp RaytraceOptions.cpp
  ReflectRule.cpp SharedGlslConstants.cpp)
add_library(osgRaytrace::options ALIAS osgrt_options)

target_include_directories(osgrt_options PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
# Linked into the osgdb_raytrace plugin, a shared module.
set_target_properties(osgrt_options PROPERTIES POSITION_INDEPENDENT_CODE ON)
