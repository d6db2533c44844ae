# osgrt_headless: offscreen rendering of OSG scenes through Mesa's OSMesa (llvmpipe), so tools
# and tests render without an X server or a GPU.

find_path(OSGRT_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSGRT_OSMESA_LIBRARY NAMES OSMesa)
if(NOT OSGRT_OSMESA_INCLUDE_DIR OR NOT OSGRT_OSMESA_LIBRARY)
  message(FATAL_ERROR "OSMesa not found (Debian: apt-get install libosmesa6-dev); osgrt_headless renders through it")
endif()

# What every GL context of the tools shares, offscreen or in a window, and nothing tied to
# OSMesa: GL info, counting OSG's GL error reports, the float read-back. A separate target so
# that a windowed tool (osgrt-view) can link it without libOSMesa, which would come first in the
# GL symbol lookup order and take the window's GL calls (see below).
add_library(osgrt_glcommon STATIC
  FramebufferCapture.cpp
  GLErrorCounter.cpp
  GLInfo.cpp)
add_library(osgRaytrace::glcommon ALIAS osgrt_glcommon)
target_include_directories(osgrt_glcommon PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(osgrt_glcommon PUBLIC osgRaytrace::glquery osgRaytrace::osg)

add_library(osgrt_headless STATIC
  HeadlessViewer.cpp
  OSMesaGraphicsContext.cpp)
add_library(osgRaytrace::headless ALIAS osgrt_headless)

target_include_directories(osgrt_headless PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(osgrt_headless SYSTEM PRIVATE "${OSGRT_OSMESA_INCLUDE_DIR}")

# Link order is load order, and load order decides which library's gl* symbols OSG gets.
# libosg calls GL directly and resolves extensions with dlsym(0, name) (osg::getGLExtensionFuncPtr),
# i.e. from the process's global scope, first definition wins. libOSMesa and libGL (GLVND, NEEDED
# by libosg and libosgViewer) both define every gl* entry point; GLVND's are dispatch stubs that
# do nothing without a current GLX context, so if libGL came first every frame would render black
# without a single error. Hence libOSMesa is NEEDED before the OSG libraries, and --no-as-needed
# keeps it there even though the executable itself may reference no OSMesa symbol directly.
# Consumers must link osgRaytrace::headless before (or instead of) osgRaytrace::osg.
target_link_libraries(osgrt_headless PUBLIC
  "-Wl,--push-state,--no-as-needed"
  "${OSGRT_OSMESA_LIBRARY}"
  "-Wl,--pop-state"
  osgRaytrace::glcommon
  osgRaytrace::osg)
