# Initial cache for the lean OpenSceneGraph fork build (cmake -C). Everything not
# set here keeps OSG's default, which is also what Debian builds with, so the
# libraries keep Debian's ABI and SONAME.
set(CMAKE_BUILD_TYPE Release CACHE STRING "")
set(BUILD_OSG_APPLICATIONS ON CACHE BOOL "")
set(BUILD_OSG_EXAMPLES OFF CACHE BOOL "")
set(BUILD_DOCUMENTATION OFF CACHE BOOL "")
set(BUILD_OSG_PLUGINS_BY_DEFAULT OFF CACHE BOOL "")
# The plugins a user of osgRaytrace needs: native formats and their serializers,
# common model and image formats, EXR screenshots, fonts, GLSL source files and
# the rot/trans/scale pseudo-loaders.
foreach(plugin osg obj ply 3ds stl rgb png jpeg bmp tga hdr exr freetype glsl
               rot trans scale normals)
  string(TOUPPER "${plugin}" plugin_upper)
  set(BUILD_OSG_PLUGIN_${plugin_upper} ON CACHE BOOL "")
endforeach()
