# osgrt_embed_shaders(OUTPUT <file.cpp> FUNCTION <name> FILES <file>...)
#
# Adds a build-time step that writes <file.cpp>, defining
#   const std::vector<osgrt::EmbeddedShader>& osgrt::<name>();
# with one entry per file: its base name and its exact bytes (EmbeddedShader.h). Editing a
# file regenerates the source at the next build. Each text becomes a C++ raw string literal
# whose delimiter GenerateEmbeddedShaders.cmake chooses so that it never occurs in the text,
# so `)"` or any other sequence in a shader is safe.
# Cached so that the function finds its script when called from any directory.
set(OSGRT_EMBED_SHADERS_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/GenerateEmbeddedShaders.cmake"
  CACHE INTERNAL "The script osgrt_embed_shaders runs")

function(osgrt_embed_shaders)
  cmake_parse_arguments(E "" "OUTPUT;FUNCTION" "FILES" ${ARGN})
  if(NOT E_OUTPUT OR NOT E_FUNCTION OR NOT E_FILES)
    message(FATAL_ERROR "osgrt_embed_shaders needs OUTPUT, FUNCTION and FILES")
  endif()
  set(names "")
  foreach(file IN LISTS E_FILES)
    get_filename_component(name "${file}" NAME)
    if(name IN_LIST names)
      message(FATAL_ERROR "osgrt_embed_shaders: two files are named '${name}'")
    endif()
    list(APPEND names "${name}")
  endforeach()
  # '|' separates the files: a ';' list would be split into several command arguments.
  string(REPLACE ";" "|" file_arg "${E_FILES}")
  add_custom_command(
    OUTPUT "${E_OUTPUT}"
    COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${E_OUTPUT}" "-DFUNCTION=${E_FUNCTION}"
            "-DFILES=${file_arg}" -P "${OSGRT_EMBED_SHADERS_SCRIPT}"
    DEPENDS ${E_FILES} "${OSGRT_EMBED_SHADERS_SCRIPT}"
    COMMENT "Embedding shaders into ${E_OUTPUT}"
    VERBATIM)
endfunction()
