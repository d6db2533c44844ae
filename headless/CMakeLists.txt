# Offscreen rendering of OSG scenes without an X server: through Mesa's OSMesa (llvmpipe), or
# through EGL on a GPU (EGL_EXT_platform_device) or Mesa's surfaceless platform.
#
# The two cannot share a process. Link order is load order, and load order decides which
# library's gl* symbols OSG gets: libosg calls GL directly and resolves extensions with
# dlsym(0, name) (osg::getGLExtensionFuncPtr), i.e. from the process's global scope, first
# definition wins. libOSMesa and libGL (GLVND, NEEDED by libosg and libosgViewer) both define
# every gl* entry point. OSMesa needs libOSMesa first: GLVND's entry points dispatch to the
# context current through libGLX or libEGL, never to OSMesa's, so every frame would render
# black without a single error. EGL needs the opposite: with libOSMesa loaded at all, libosg's
# calls would reach OSMesa, which has no current context. So each tool is built twice, once per
# backend, behind a front executable that picks one (osgrt_add_headless_executable below).

find_path(OSGRT_OSMESA_INCLUDE_DIR GL/osmesa.h)
find_library(OSGRT_OSMESA_LIBRARY NAMES OSMesa)
if(NOT OSGRT_OSMESA_INCLUDE_DIR OR NOT OSGRT_OSMESA_LIBRARY)
  message(FATAL_ERROR "OSMesa not found (Debian: apt-get install libosmesa6-dev); osgrt_headless renders through it")
endif()
find_path(OSGRT_EGL_INCLUDE_DIR EGL/egl.h)
find_library(OSGRT_EGL_LIBRARY NAMES EGL)
find_library(OSGRT_GLVND_GL_LIBRARY NAMES GL)
if(NOT OSGRT_EGL_INCLUDE_DIR OR NOT OSGRT_EGL_LIBRARY OR NOT OSGRT_GLVND_GL_LIBRARY)
  message(FATAL_ERROR "EGL not found (Debian: apt-get install libegl-dev libegl-mesa0); osgrt_headless_egl renders through it")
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

# What both offscreen backends share: the HeadlessGraphicsContext interface.
add_library(osgrt_headless_common STATIC HeadlessGraphicsContext.cpp)
add_library(osgRaytrace::headless_common ALIAS osgrt_headless_common)
target_include_directories(osgrt_headless_common PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(osgrt_headless_common PUBLIC osgRaytrace::glcommon)

# The OSMesa backend. libOSMesa is NEEDED before the OSG libraries, and --no-as-needed keeps it
# there even though the executable itself may reference no OSMesa symbol directly. Consumers
# must link osgRaytrace::headless before (or instead of) osgRaytrace::osg.
add_library(osgrt_headless STATIC
  HeadlessViewer.cpp
  OSMesaGraphicsContext.cpp)
add_library(osgRaytrace::headless ALIAS osgrt_headless)
target_include_directories(osgrt_headless SYSTEM PRIVATE "${OSGRT_OSMESA_INCLUDE_DIR}")
target_link_libraries(osgrt_headless PUBLIC
  "-Wl,--push-state,--no-as-needed"
  "${OSGRT_OSMESA_LIBRARY}"
  "-Wl,--pop-state"
  osgrt_headless_common)

# The EGL backend: libEGL and GLVND's libGL (libosg's, whose entry points dispatch to the
# context current through libEGL), never libOSMesa.
add_library(osgrt_headless_egl STATIC
  EGLDisplayChoice.cpp
  EGLGraphicsContext.cpp
  HeadlessViewer.cpp)
add_library(osgRaytrace::headless_egl ALIAS osgrt_headless_egl)
target_include_directories(osgrt_headless_egl SYSTEM PRIVATE "${OSGRT_EGL_INCLUDE_DIR}")
target_link_libraries(osgrt_headless_egl PUBLIC "${OSGRT_EGL_LIBRARY}" "${OSGRT_GLVND_GL_LIBRARY}"
                                                osgrt_headless_common)

# The front executables' logic; it links no GL library (libEGL and libOSMesa are dlopen()ed).
add_library(osgrt_headless_front STATIC BackendChoice.cpp BackendFront.cpp)
target_include_directories(osgrt_headless_front PUBLIC "${PROJECT_SOURCE_DIR}")
target_include_directories(osgrt_headless_front SYSTEM PRIVATE "${OSGRT_EGL_INCLUDE_DIR}")
target_link_libraries(osgrt_headless_front PRIVATE ${CMAKE_DL_LIBS})

# For libraries that call setUpHeadlessViewer() without choosing a backend (osgrt_bench): it
# links the backend library the executable names in its property OSGRT_HEADLESS_BACKEND, which
# osgrt_add_headless_executable() sets, so the static library comes after them on the line.
add_library(osgrt_headless_backend INTERFACE)
add_library(osgRaytrace::headless_backend ALIAS osgrt_headless_backend)
target_link_libraries(osgrt_headless_backend INTERFACE
  "$<TARGET_PROPERTY:OSGRT_HEADLESS_BACKEND>")

set(OSGRT_HEADLESS_FRONT_MAIN "${CMAKE_CURRENT_SOURCE_DIR}/BackendFrontMain.cpp" CACHE INTERNAL "")

# osgrt_add_headless_executable(NAME name SOURCES file... [LINK target...] [NO_CONTEXT_EXIT n]
#                               [INSTALL])
# Builds name-osmesa and name-egl from SOURCES (compiled once, an object library name_parts
# linked to LINK and osgRaytrace::headless_common), each with its backend library first, and
# the front `name` that runs one of them (headless/BackendFront.h). NO_CONTEXT_EXIT (default 1):
# the tool's exit status when no backend can start. INSTALL installs all three.
function(osgrt_add_headless_executable)
  cmake_parse_arguments(H "INSTALL" "NAME;NO_CONTEXT_EXIT" "SOURCES;LINK" ${ARGN})
  if(NOT H_NO_CONTEXT_EXIT)
    set(H_NO_CONTEXT_EXIT 1)
  endif()
  add_library(${H_NAME}_parts OBJECT ${H_SOURCES})
  target_link_libraries(${H_NAME}_parts PUBLIC osgRaytrace::headless_common ${H_LINK})
  foreach(backend osmesa egl)
    set(library osgRaytrace::headless)
    if(backend STREQUAL "egl")
      set(library osgRaytrace::headless_egl)
    endif()
    add_executable(${H_NAME}-${backend})
    # The backend library first: for OSMesa, its libOSMesa must precede OSG (see above).
    set_target_properties(${H_NAME}-${backend} PROPERTIES OSGRT_HEADLESS_BACKEND ${library})
    target_link_libraries(${H_NAME}-${backend} PRIVATE ${library} ${H_NAME}_parts)
  endforeach()
  add_executable(${H_NAME} "${OSGRT_HEADLESS_FRONT_MAIN}")
  target_compile_definitions(${H_NAME} PRIVATE OSGRT_FRONT_PROGRAM="${H_NAME}"
                                               OSGRT_FRONT_NO_CONTEXT_EXIT=${H_NO_CONTEXT_EXIT})
  target_link_libraries(${H_NAME} PRIVATE osgrt_headless_front)
  # Building the front builds what it runs.
  add_dependencies(${H_NAME} ${H_NAME}-osmesa ${H_NAME}-egl)
  if(H_INSTALL)
    install(TARGETS ${H_NAME} ${H_NAME}-osmesa ${H_NAME}-egl
            RUNTIME DESTINATION "${OSGRT_INSTALL_BINDIR}")
  endif()
endfunction()
