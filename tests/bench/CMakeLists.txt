# osgrt-bench and the README numbers it produces (label "bench").

# The scaling mode's reduction of its repetitions, compiled from the bench's sources alone (no GL,
# no Embree), so that it runs in every build.
add_executable(scaling_repetitions_reduce_to_median_min_max
  scaling_repetitions_reduce_to_median_min_max.cpp
  "${PROJECT_SOURCE_DIR}/apps/osgrt-bench/ScalingRepeats.cpp"
  "${PROJECT_SOURCE_DIR}/apps/osgrt-bench/Spread.cpp")
target_include_directories(scaling_repetitions_reduce_to_median_min_max PRIVATE
  "${PROJECT_SOURCE_DIR}/apps/osgrt-bench" "${PROJECT_SOURCE_DIR}/tests/collect")
target_link_libraries(scaling_repetitions_reduce_to_median_min_max PRIVATE osgRaytrace::osg)
osgrt_add_test(NAME bench.scaling_repetitions_reduce_to_median_min_max
  COMMAND scaling_repetitions_reduce_to_median_min_max LABELS bench)

osgrt_add_test(NAME bench_readme_table_matches_csv
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/readme_table_matches_csv.sh" "${PROJECT_SOURCE_DIR}"
  LABELS bench)

if(NOT TARGET osgrt-bench)
  osgrt_add_test(NAME bench_needs_openexr
    COMMAND sh -c "echo 'skipped: osgrt-bench needs OpenEXR 3 (the reference tracer)'; exit 77"
    LABELS bench)
  return()
endif()
set(command sh "${CMAKE_CURRENT_SOURCE_DIR}/bench_writes_one_row_per_scene_and_method.sh"
    $<TARGET_FILE:osgrt-bench>)
osgrt_add_test(NAME bench_writes_one_row_per_scene_and_method COMMAND ${command}
  NEEDS_FORK LABELS bench TIMEOUT 600)
# watertight never hits: its rows' accuracy must fail the bounds, the other methods' must not.
osgrt_add_mutation_test(NAME mutation.bench_writes_one_row_per_scene_and_method.watertight_never_hits
  SHADER intersection.glsl "/^bool intersectWatertight(/,/^{/ s/^{/{\\n    return false\\x3b/"
  EXPECT "^FAIL: .* watertight: accuracy within twice the measured "
  REJECT "^FAIL: .* (barycentric|geometric|moller-trumbore|baldwin-weber): accuracy"
  COMMAND ${command} NEEDS_FORK TIMEOUT 600)
