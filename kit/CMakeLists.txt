# The CI kit's CMake package: `find_package(osgRaytrace CONFIG)` in a downstream project gives
# the installed tools as imported executables and osgrt_add_render_test(). Everything lands in
# <libdir>/cmake/osgRaytrace/ under the install prefix; the config computes every path from there.
include(CMakePackageConfigHelpers)
set(OSGRT_INSTALL_PACKAGEDIR "${OSGRT_INSTALL_LIBDIR}/cmake/osgRaytrace")
# From the package folder up to the prefix: ../../.. for lib/, one more for lib/<multiarch>/.
file(RELATIVE_PATH OSGRT_PACKAGEDIR_TO_PREFIX "/${OSGRT_INSTALL_PACKAGEDIR}" "/")
set(OSGRT_INSTALL_SCENEDIR "share/osgRaytrace/scenes")
configure_file(osgRaytraceConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/osgRaytraceConfig.cmake" @ONLY)
# 0.x: a minor version may change the function's arguments, so only the same minor matches.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/osgRaytraceConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/osgRaytraceConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/osgRaytraceConfigVersion.cmake"
  osgRaytraceRenderTests.cmake
  osgrt-render-test.cmake
  osgrt-diff-cli.cmake
  osgrt-report.cmake
  DESTINATION "${OSGRT_INSTALL_PACKAGEDIR}")
# The bundled scenes, so downstream tests (examples/render-tests) can render them.
file(GLOB bundled_scenes "${PROJECT_SOURCE_DIR}/scenes/*.osgt")
install(FILES ${bundled_scenes} DESTINATION "${OSGRT_INSTALL_SCENEDIR}")
