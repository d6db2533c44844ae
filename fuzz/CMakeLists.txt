# Fuzz targets (fuzz/README.md). With OSGRT_BUILD_FUZZERS (clang, the `fuzz` preset) each is a
# libFuzzer binary that tools/run-fuzz.sh runs; in every other build the same entry point is
# linked with ReplayMain.cpp and CTest replays the committed corpus through it, so the
# regression inputs are checked by the normal and the sanitized test runs too.
add_library(osgrt_fuzz_support STATIC
  FuzzedSceneGraph.cpp
  OsgdbSceneInput.cpp
  PipelineChecks.cpp)
target_include_directories(osgrt_fuzz_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(osgrt_fuzz_support PUBLIC osgRaytrace::options osgRaytrace::pack osgRaytrace::accel
                                                osgRaytrace::collect osgRaytrace::osg)

set(fuzz_targets options_parser scene_graph bvh_builder osgt_reader osgb_reader osg_reader)

add_custom_target(osgrt_fuzzers)
foreach(target IN LISTS fuzz_targets)
  add_executable(fuzz_${target} ${target}_fuzzer.cpp)
  target_link_libraries(fuzz_${target} PRIVATE osgrt_fuzz_support)
  add_dependencies(osgrt_fuzzers fuzz_${target})
  if(OSGRT_BUILD_FUZZERS)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE ReplayMain.cpp)
    osgrt_add_test(NAME fuzz_corpus_${target}_replays_cleanly
      COMMAND fuzz_${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}"
      LABELS fuzz TIMEOUT 120)
  endif()
endforeach()
