# osgrt-mirror-measure: mirror error against a supersampled reference, frame-to-frame change of a
# camera path, and that path's cameras (docs/texture-lod.md).
add_library(osgrt_mirror_measures STATIC MirrorMeasures.cpp CameraPath.cpp)
target_include_directories(osgrt_mirror_measures PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(osgrt_mirror_measures PUBLIC osgrt_reference_tracer)
add_executable(osgrt-mirror-measure mirror_measure_main.cpp)
target_link_libraries(osgrt-mirror-measure PRIVATE osgrt_mirror_measures osgRaytrace::cli)
