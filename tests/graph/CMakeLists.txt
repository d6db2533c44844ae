# Tests of stage 3 ("graph") that need no GL context (label `graph`).
add_executable(graph_moving_instances_rewrite_only_their_buffer
  moving_instances_rewrite_only_their_buffer.cpp)
target_link_libraries(graph_moving_instances_rewrite_only_their_buffer PRIVATE
  osgRaytrace::graph osgrt_pack_test_support)
osgrt_add_test(NAME graph.moving_instances_rewrite_only_their_buffer
  COMMAND graph_moving_instances_rewrite_only_their_buffer LABELS graph TIMEOUT 120)
