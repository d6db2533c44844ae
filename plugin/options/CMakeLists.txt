# The pseudo-loader's options: parsing of depth=, mode=, method=, reflect=, stats.
add_library(osgrt_options STATIC FileNameParameters.cpp RaytraceOptions.cpp)
add_library(osgRaytrace::options ALIAS osgrt_options)

target_include_directories(osgrt_options PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(osgrt_options PUBLIC osgRaytrace::collect)
# Linked into the osgdb_raytrace plugin, a shared module.
set_target_properties(osgrt_options PROPERTIES POSITION_INDEPENDENT_CODE ON)
