# The layout's names and numbers that the shaders share: the buffer table and the GLSL constant
# list, built from SceneLayout.h. A library of its own so that the build-time generator of the
# shaders' constants (shadersource/) links it without the rest of the stage. It uses OSG's
# headers only (GL's enum values) and links no OSG library, so the generator, which runs during
# the build, loads nothing but the C++ runtime.
add_library(osgrt_pack_layout STATIC
  LayoutGlslConstants.cpp
  PackedBufferTable.cpp)
add_library(osgRaytrace::packLayout ALIAS osgrt_pack_layout)
target_include_directories(osgrt_pack_layout PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_include_directories(osgrt_pack_layout SYSTEM PUBLIC ${OPENSCENEGRAPH_INCLUDE_DIRS})
set_target_properties(osgrt_pack_layout PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Stage 3, "pack": CollectedScene -> buffer textures in the layout of shaders/scene_layout.glsl.
add_library(osgrt_pack STATIC
  BaldwinWeberTransform.cpp
  ImageToRGBA8.cpp
  LayoutWriters.cpp
  MipLevels.cpp
  MaterialTable.cpp
  OctahedralNormal.cpp
  PackStats.cpp
  PackedScene.cpp
  ScenePacker.cpp
  ScenePlan.cpp
  SharedVertexTable.cpp
  TextureBufferLimit.cpp
  TextureTable.cpp)
add_library(osgRaytrace::pack ALIAS osgrt_pack)

# Consumers include "pack/ScenePacker.h" and so on.
target_include_directories(osgrt_pack PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(osgrt_pack PUBLIC osgRaytrace::packLayout osgRaytrace::accel
                                        osgRaytrace::collect osgRaytrace::osg)
# Linked into the osgdb_raytrace plugin, a shared module.
set_target_properties(osgrt_pack PROPERTIES POSITION_INDEPENDENT_CODE ON)
