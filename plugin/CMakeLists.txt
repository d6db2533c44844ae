# The raytrace pseudo-loader and the pipeline stages it is built from, one folder per stage.
add_subdirectory(messages)
add_subdirectory(options)
add_subdirectory(collect)
add_subdirectory(floor)
add_subdirectory(accel)
add_subdirectory(pack)
add_subdirectory(shadersource)
add_subdirectory(graph)
add_subdirectory(keys)

# osgDB loads plugins named osgdb_<ext> from <libdir>/osgPlugins-<version>/; the build puts it
# there so OSG_LIBRARY_PATH=<build>/lib finds it (osgrt-env.sh).
add_library(osgdb_raytrace MODULE ReaderWriterRaytrace.cpp)
target_link_libraries(osgdb_raytrace PRIVATE osgRaytrace::keys osgRaytrace::graph
                                              osgRaytrace::options osgRaytrace::pack
                                              osgRaytrace::accel
                                              osgRaytrace::collect osgRaytrace::floor
                                              osgRaytrace::shadersource
                                              osgRaytrace::messages
                                              osgRaytrace::osg)
set_target_properties(osgdb_raytrace PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib/osgPlugins-${OPENSCENEGRAPH_VERSION}")
install(TARGETS osgdb_raytrace LIBRARY DESTINATION "${OSGRT_INSTALL_PLUGINDIR}")
