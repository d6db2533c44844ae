# The independent answers the plugin's output is tested and measured against, and the tools that
# compute them: the CPU reference renderer (osgrt-reference), the image comparator
# (osgrt-diff), the FLIP image difference (flip/) and the ray/triangle stability measurement
# (osgrt-stability). The reference renderer shares only the collector (plugin/collect) with the
# plugin, and reads and writes EXR through OpenEXR directly rather than through OSG's exr plugin.
# Their tests are in tests/reference, tests/flip and tests/intersection.

find_package(OpenEXR 3 CONFIG)
add_subdirectory(image)
add_subdirectory(flip)
if(OpenEXR_FOUND)
  add_subdirectory(tracer)
  add_subdirectory(tools)
  add_subdirectory(diff)
  add_subdirectory(measure)
else()
  message(WARNING "OpenEXR 3 not found (Debian: libopenexr-dev): the reference renderer is not built")
endif()
add_subdirectory(stability)
