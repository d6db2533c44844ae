# The Embree CPU anchor: the collected scene in Embree 3, traced single-ray and in packets of 8
# on all cores.
find_package(embree 3 CONFIG)
if(NOT embree_FOUND)
  message(WARNING "Embree 3 not found (Debian: libembree-dev): the Embree anchor is not built")
  return()
endif()

add_library(osgrt_embree_anchor STATIC EmbreeScene.cpp EmbreeTracer.cpp EmbreePacketTracer.cpp)
target_include_directories(osgrt_embree_anchor PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(osgrt_embree_anchor PUBLIC embree osgRaytrace::collect osgRaytrace::osg)
find_package(Threads REQUIRED)
target_link_libraries(osgrt_embree_anchor PRIVATE Threads::Threads)
add_library(osgRaytrace::embree_anchor ALIAS osgrt_embree_anchor)
