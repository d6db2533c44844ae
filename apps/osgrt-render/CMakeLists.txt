# osgrt-render (the front, --backend), osgrt-render-osmesa and osgrt-render-egl: see
# osgrt_add_headless_executable() in headless/CMakeLists.txt.
osgrt_add_headless_executable(NAME osgrt-render NO_CONTEXT_EXIT 5 INSTALL
  SOURCES ImageOutput.cpp RenderOptions.cpp main.cpp
  LINK osgRaytrace::cli)
