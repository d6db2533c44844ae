# osgrt-soak (the front, --backend), osgrt-soak-osmesa and osgrt-soak-egl: see
# osgrt_add_headless_executable() in headless/CMakeLists.txt.
osgrt_add_headless_executable(NAME osgrt-soak NO_CONTEXT_EXIT 4
  SOURCES ResourceSample.cpp main.cpp
  LINK osgRaytrace::cli)
