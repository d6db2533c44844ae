add_subdirectory(cli)
add_subdirectory(osgrt-render)
add_subdirectory(osgrt-bench)
add_subdirectory(osgrt-soak)
