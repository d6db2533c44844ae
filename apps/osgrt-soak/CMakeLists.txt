add_executable(osgrt-soak ResourceSample.cpp main.cpp)
# osgRaytrace::headless brings OSG after libOSMesa (see headless/CMakeLists.txt).
target_link_libraries(osgrt-soak PRIVATE osgRaytrace::headless osgRaytrace::cli)
