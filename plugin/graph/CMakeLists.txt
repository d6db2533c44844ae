# Stage 4, "graph": the two-pass scene graph, pass 2's program and its run-time settings.
add_library(osgrt_graph STATIC
  BackgroundColorCallback.cpp
  ContextProbe.cpp
  ContextSupportCallback.cpp
  DrawableMotionCallback.cpp
  ModelBoundCallback.cpp
  PackedSceneBinding.cpp
  PassTwoCopy.cpp
  RaytraceControls.cpp
  RaytraceGraph.cpp
  RaytraceProgram.cpp
  RebasedViewCallback.cpp
  SceneFeatureDefines.cpp)
add_library(osgRaytrace::graph ALIAS osgrt_graph)

target_include_directories(osgrt_graph PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(osgrt_graph PUBLIC osgRaytrace::glquery osgRaytrace::options osgRaytrace::pack
                                         osgRaytrace::messages
                                         osgRaytrace::shadersource osgRaytrace::osg)
# Linked into the osgdb_raytrace plugin, a shared module.
set_target_properties(osgrt_graph PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The one GL_MAX_TEXTURE_BUFFER_SIZE query, a library of its own so that headless/ (GLInfo) uses
# it without linking the graph.
add_library(osgrt_glquery STATIC MaxTextureBufferSize.cpp)
add_library(osgRaytrace::glquery ALIAS osgrt_glquery)
target_include_directories(osgrt_glquery PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(osgrt_glquery PUBLIC osgRaytrace::osg)
set_target_properties(osgrt_glquery PROPERTIES POSITION_INDEPENDENT_CODE ON)
