# osgrt-view: osgviewer in a GLFW window. It links no OSMesa (osgRaytrace::glcommon, not
# osgRaytrace::headless): libOSMesa in the process would come first in the GL symbol lookup and
# take the window's GL calls (headless/CMakeLists.txt explains the lookup).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSGRT_GLFW REQUIRED IMPORTED_TARGET glfw3>=3.3)
# GLVND's libGL: the read-back calls gl* directly, and libGL dispatches to the window's GLX or
# EGL context (osgrt-render gets the same symbols from libOSMesa instead).
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)

# The parts without a window, for the unit tests (tests/view).
add_library(osgrt_view_logic STATIC DropHandler.cpp KeyTranslation.cpp ViewOptions.cpp)
target_include_directories(osgrt_view_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(osgrt_view_logic PUBLIC osgRaytrace::cli osgRaytrace::osg PkgConfig::OSGRT_GLFW)

add_executable(osgrt-view
  EmbeddedViewer.cpp
  FullscreenKeyHandler.cpp
  GLEntryPoints.cpp
  GlfwEventBridge.cpp
  GlfwWindow.cpp
  main.cpp)
target_link_libraries(osgrt-view PRIVATE osgrt_view_logic osgRaytrace::glcommon
  osgRaytrace::imageoutput PkgConfig::OSGRT_GLFW OpenGL::GL ${CMAKE_DL_LIBS})
install(TARGETS osgrt-view RUNTIME DESTINATION "${OSGRT_INSTALL_BINDIR}")
