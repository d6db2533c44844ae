# The CPU reference renderer (osgrt-reference), the image comparison (osgrt-compare) and the
# tests that prove both, label "reference". Independent of the code under test: the reference
# shares only the collector (plugin/collect) with the plugin, and reads and writes EXR through
# OpenEXR directly rather than through OSG's exr plugin.

find_package(OpenEXR 3 CONFIG)
if(NOT OpenEXR_FOUND)
  message(WARNING "OpenEXR 3 not found (Debian: libopenexr-dev): the reference renderer is not built")
  osgrt_add_test(NAME reference_renderer_needs_openexr
    COMMAND sh -c "echo 'skipped: OpenEXR 3 development files are not installed'; exit 77"
    LABELS reference)
  return()
endif()

add_subdirectory(image)
add_subdirectory(tracer)
add_subdirectory(tools)
add_subdirectory(checks)
