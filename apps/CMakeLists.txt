add_subdirectory(cli)
add_subdirectory(osgrt-render)
