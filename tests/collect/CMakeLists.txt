# Unit tests of stage 1 ("collect"): each executable proves one behaviour against answers
# computed by hand in the test, and is named for it.
set(collect_tests
  transforms_place_triangles_in_world
  primitive_modes_and_index_types_triangulate
  normals_generated_flat_or_expanded
  texcoords_and_colors_follow_state_and_bindings
  degenerate_and_nonfinite_triangles_dropped
  stateset_override_and_protected_rules
  reflection_coefficient_inheritance_and_rules
  reflect_rule_parsing_and_globs
  floor_option_parsing_and_round_trip
  lights_in_world_and_viewer_headlight
  empty_and_untriangulated_scenes
  sample_models_give_plausible_counts
  moving_transforms_marked_movable
  cyclic_graphs_cut_once)

foreach(test IN LISTS collect_tests)
  add_executable(collect_${test} ${test}.cpp)
  target_link_libraries(collect_${test} PRIVATE osgRaytrace::collect)
  osgrt_add_test(NAME collect.${test} COMMAND collect_${test} LABELS collect TIMEOUT 120)
endforeach()
