# The reference renderer's command line; it lands in ${CMAKE_BINARY_DIR}/bin with osgrt-render.
add_executable(osgrt-reference reference_main.cpp ReferenceOptions.cpp)
target_link_libraries(osgrt-reference PRIVATE osgrt_reference_tracer osgRaytrace::floor osgRaytrace::cli)
