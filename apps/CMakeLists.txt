add_subdirectory(osgrt-render)
