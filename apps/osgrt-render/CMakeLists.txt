# Writing images through osgDB with reasons, shared with osgrt-view (which must not link the
# OSMesa headless library, so this cannot live there).
add_library(osgrt_imageoutput STATIC ImageOutput.cpp)
add_library(osgRaytrace::imageoutput ALIAS osgrt_imageoutput)
target_include_directories(osgrt_imageoutput PUBLIC "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(osgrt_imageoutput PUBLIC osgRaytrace::osg)

add_executable(osgrt-render
  RenderOptions.cpp
  main.cpp)
# osgRaytrace::headless brings OSG after libOSMesa; naming osgRaytrace::osg first here would
# undo that order (see headless/CMakeLists.txt).
target_link_libraries(osgrt-render PRIVATE osgRaytrace::headless osgRaytrace::cli
  osgRaytrace::imageoutput)
install(TARGETS osgrt-render RUNTIME DESTINATION "${OSGRT_INSTALL_BINDIR}")
