# Writing images through osgDB with reasons, shared with osgrt-view (which must not link the
# OSMesa headless library, so this cannot live there).
add_library(osgrt_imageoutput STATIC ImageOutput.cpp)
add_library(osgRaytrace::imageoutput ALIAS osgrt_imageoutput)
target_include_directories(osgrt_imageoutput PUBLIC "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(osgrt_imageoutput PUBLIC osgRaytrace::osg)

# osgrt-render (the front, --backend), osgrt-render-osmesa and osgrt-render-egl: see
# osgrt_add_headless_executable() in headless/CMakeLists.txt.
osgrt_add_headless_executable(NAME osgrt-render NO_CONTEXT_EXIT 5 INSTALL
  SOURCES RenderOptions.cpp main.cpp
  LINK osgRaytrace::cli osgRaytrace::imageoutput)
