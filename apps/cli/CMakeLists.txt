# What the tools share: one argument loop (ArgumentCursor) with typed value parsers (--size,
# --camera, numbers), so every tool accepts and rejects the same text with the same message, and
# loading a scene with reasons.
add_library(osgrt_cli STATIC ArgumentCursor.cpp CommandLineValues.cpp SceneLoader.cpp ToolVersion.cpp)
add_library(osgRaytrace::cli ALIAS osgrt_cli)
target_include_directories(osgrt_cli PUBLIC "${PROJECT_SOURCE_DIR}/apps")
target_link_libraries(osgrt_cli PUBLIC osgRaytrace::osg)
# Only ToolVersion.cpp sees it, so a version bump recompiles one file.
set_source_files_properties(ToolVersion.cpp PROPERTIES
  COMPILE_DEFINITIONS OSGRT_PROJECT_VERSION="${PROJECT_VERSION}")
