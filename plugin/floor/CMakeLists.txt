# floor=COEF: the ground plane the loader and osgrt-reference add under a model, built here once
# as an OSG subgraph so that both trace the same geometry, texture and coefficient.
add_library(osgrt_floor STATIC CheckerImage.cpp GroundPlane.cpp ModelBox.cpp)
add_library(osgRaytrace::floor ALIAS osgrt_floor)

# Consumers include "floor/GroundPlane.h".
target_include_directories(osgrt_floor PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
# The option (options/RaytraceOptions.h FloorOption), the user value's name
# (collect/ReflectionMarking.h) and the array reads (collect/ArrayAccess.h).
target_link_libraries(osgrt_floor PUBLIC osgRaytrace::options osgRaytrace::collect
                                         osgRaytrace::osg)
# Linked into the osgdb_raytrace plugin, a shared module.
set_target_properties(osgrt_floor PROPERTIES POSITION_INDEPENDENT_CODE ON)
