add_executable(osgrt-render
  ImageOutput.cpp
  RenderOptions.cpp
  main.cpp)
# osgRaytrace::headless brings OSG after libOSMesa; naming osgRaytrace::osg first here would
# undo that order (see headless/CMakeLists.txt).
target_link_libraries(osgrt-render PRIVATE osgRaytrace::headless osgRaytrace::cli)
install(TARGETS osgrt-render RUNTIME DESTINATION "${OSGRT_INSTALL_BINDIR}")
