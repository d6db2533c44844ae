# debian/ (osgRaytrace's own Debian packages, docs/packaging.md) against the CMake install rules
# and dpkg's reading of its files; the package build itself is packaging/build-project-debs.sh.
osgrt_add_test(NAME debian_install_files_cover_cmake_install
  COMMAND python3 "${CMAKE_CURRENT_SOURCE_DIR}/debian_install_files_cover_cmake_install.py"
          "${PROJECT_SOURCE_DIR}" "${CMAKE_BINARY_DIR}"
  LABELS packaging TIMEOUT 60)
osgrt_add_test(NAME debian_metadata_consistent
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/debian_metadata_consistent.sh" "${PROJECT_SOURCE_DIR}"
  LABELS packaging TIMEOUT 60)
# The packaging commands (packaging/) are too slow for CI: their report in docs/packaging.md is
# checked against the current series instead.
osgrt_add_test(NAME packaging_report_matches_series
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/packaging_report_matches_series.sh"
  ENVIRONMENT "OSGRT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  LABELS packaging TIMEOUT 30)
