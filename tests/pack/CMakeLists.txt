# Tests of stage 3 ("pack") and of the GLSL that reads its layout (label `pack`).

add_library(osgrt_pack_test_support STATIC
  PackTestScene.cpp
  SceneLayoutDecoder.cpp
  TextureSamplingReference.cpp)
# The generic CHECK macros live with the collect tests.
target_include_directories(osgrt_pack_test_support PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/tests/collect")
target_link_libraries(osgrt_pack_test_support PUBLIC osgRaytrace::pack osgRaytrace::shadersource)

# CPU tests: pack a hand-built CollectedScene, check what the buffers hold.
set(pack_tests
  packed_scene_decodes_to_collected_values
  untextured_drawables_upload_no_texcoords
  identical_materials_stored_once
  shared_texture_stored_once
  mip_levels_box_filtered
  many_textures_all_addressable
  texture_buffer_limit_fails_with_sizes
  far_from_origin_keeps_float_precision
  images_convert_to_rgba8_or_are_rejected
  pack_stats_count_bytes_per_block
  baldwin_weber_layout_decodes_to_collected_triangles
  shared_vertices_store_each_vertex_once
  layout_constants_match_glsl
  shader_sources_embedded_overridable_and_included)

foreach(test IN LISTS pack_tests)
  add_executable(pack_${test} ${test}.cpp)
  target_link_libraries(pack_${test} PRIVATE osgrt_pack_test_support)
  osgrt_add_test(NAME pack.${test} COMMAND pack_${test} LABELS pack TIMEOUT 120)
endforeach()

# The scaling scene's grid is the shared-vertex test's known vertex count.
target_link_libraries(pack_shared_vertices_store_each_vertex_once PRIVATE osgrt_scene_building)

# The layout test sees a hand-written constant or sampler, an undeclared name and a wrong record
# heading (the shaders broken through OSGRT_SHADER_DIR; ';' is \x3b to CMake's lists).
# The shader define names of the option table (options/SharedGlslConstants.h).
target_link_libraries(pack_layout_constants_match_glsl PRIVATE osgRaytrace::options)
set(layout_test $<TARGET_FILE:pack_layout_constants_match_glsl>)
osgrt_add_mutation_test(NAME mutation.pack_layout_constants.hand_written_constant
  SHADER scene_layout.glsl
    "s/^uniform int osgrt_lightCount\\x3b/const int OSGRT_LIGHT_SLOTS = 7\\x3b\\n&/"
  EXPECT "FAILED scene_layout.glsl declares const int OSGRT_LIGHT_SLOTS itself"
  COMMAND ${layout_test})
osgrt_add_mutation_test(NAME mutation.pack_layout_constants.hand_written_sampler
  SHADER scene_layout.glsl
    "s/^uniform int osgrt_lightCount\\x3b/uniform samplerBuffer osgrt_sceneRecords\\x3b\\n&/"
  EXPECT "FAILED scene_layout.glsl declares samplerBuffer osgrt_sceneRecords itself"
  COMMAND ${layout_test})
osgrt_add_mutation_test(NAME mutation.pack_layout_constants.undeclared_field_slot
  SHADER scene_layout.glsl "s/base + OSGRT_LIGHT_ATTENUATION_CUTOFF/base + OSGRT_LIGHT_CUTOFF/"
  EXPECT "FAILED scene_layout.glsl uses OSGRT_LIGHT_CUTOFF, which no generated file declares"
  COMMAND ${layout_test})
osgrt_add_mutation_test(NAME mutation.pack_layout_constants.record_heading
  SHADER scene_layout.glsl "s/Light, 7 slots (112 bytes)/Light, 8 slots (128 bytes)/"
  EXPECT "FAILED the layout comment's heading .8 slots .128 bytes. .OSGRT_LIGHT_SLOTS.. against the generated 7"
  COMMAND ${layout_test})

# The shader embedding itself, on a file made to break naive embeddings.
set(tricky_file "${CMAKE_CURRENT_SOURCE_DIR}/data/embedding/raw_string_terminators.glsl")
set(tricky_source "${CMAKE_CURRENT_BINARY_DIR}/TrickyEmbeddedShaders.cpp")
osgrt_embed_shaders(OUTPUT "${tricky_source}" FUNCTION trickyEmbeddedShaders FILES "${tricky_file}")
add_executable(pack_embedded_text_survives_raw_string_terminators
  embedded_text_survives_raw_string_terminators.cpp "${tricky_source}")
target_link_libraries(pack_embedded_text_survives_raw_string_terminators PRIVATE
  osgrt_pack_test_support)
osgrt_add_test(NAME pack.embedded_text_survives_raw_string_terminators
  COMMAND pack_embedded_text_survives_raw_string_terminators "${tricky_file}"
  LABELS pack)

# The GLSL reader against the C++ writer, through OSMesa. Zero GL errors needs the fork.
add_executable(pack_glsl_layout_reader_matches_packer glsl_layout_reader_matches_packer.cpp)
# osgRaytrace::headless first: it must bring libOSMesa before OSG (headless/CMakeLists.txt).
# osgRaytrace::graph binds the packed buffers as the plugin does.
target_link_libraries(pack_glsl_layout_reader_matches_packer PRIVATE
  osgRaytrace::headless osgrt_pack_test_support osgRaytrace::graph)
osgrt_add_test(NAME pack.glsl_layout_reader_matches_packer NEEDS_FORK
  COMMAND pack_glsl_layout_reader_matches_packer
          "${CMAKE_CURRENT_SOURCE_DIR}/data/read_packed_scene.frag"
  LABELS pack gl TIMEOUT 120)
