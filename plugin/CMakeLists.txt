# The raytrace pseudo-loader and the pipeline stages it is built from, one folder per stage.
add_subdirectory(collect)
add_subdirectory(pack)
add_subdirectory(shadersource)
