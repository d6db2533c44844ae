# What the tools share: parsing of command-line values (--size, --camera), so osgrt-render and
# osgrt-reference accept and reject exactly the same text, and loading a scene with reasons.
add_library(osgrt_cli STATIC CommandLineValues.cpp SceneLoader.cpp)
add_library(osgRaytrace::cli ALIAS osgrt_cli)
target_include_directories(osgrt_cli PUBLIC "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(osgrt_cli PUBLIC osgRaytrace::osg)
