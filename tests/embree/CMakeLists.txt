# The Embree CPU anchor (apps/embree-anchor): against the reference tracer, its packets against
# its single rays, and osgrt-bench's scaling mode; label "embree".
if(NOT TARGET osgrt_embree_anchor)
  foreach(name embree.first_hits_match_reference embree.packets_match_single_rays)
    osgrt_add_test(NAME ${name}
      COMMAND sh -c "echo 'skipped: needs Embree 3 (Debian: libembree-dev)'; exit 77"
      LABELS embree)
  endforeach()
  return()
endif()

# rtcIntersect8 against rtcIntersect1 on the same rays, grouped as osgrt-bench groups them.
add_executable(embree_packets_match_single_rays embree_packets_match_single_rays.cpp
  "${PROJECT_SOURCE_DIR}/apps/osgrt-bench/PixelTilePackets.cpp")
target_include_directories(embree_packets_match_single_rays PRIVATE
  "${PROJECT_SOURCE_DIR}/tests/collect" "${PROJECT_SOURCE_DIR}/apps/osgrt-bench")
target_link_libraries(embree_packets_match_single_rays PRIVATE
  osgRaytrace::embree_anchor osgrt_scene_building)
osgrt_add_test(NAME embree.packets_match_single_rays
  COMMAND embree_packets_match_single_rays LABELS embree TIMEOUT 300)

if(NOT TARGET osgrt_reference_tracer)
  osgrt_add_test(NAME embree.first_hits_match_reference
    COMMAND sh -c "echo 'skipped: needs Embree 3 and the reference tracer (OpenEXR)'; exit 77"
    LABELS embree)
  return()
endif()

add_executable(embree_first_hits_match_reference embree_first_hits_match_reference.cpp)
target_include_directories(embree_first_hits_match_reference PRIVATE
  "${PROJECT_SOURCE_DIR}/tests/collect")
target_link_libraries(embree_first_hits_match_reference PRIVATE
  osgRaytrace::embree_anchor osgrt_reference_tracer osgrt_scene_building)
osgrt_add_test(NAME embree.first_hits_match_reference
  COMMAND embree_first_hits_match_reference LABELS embree TIMEOUT 300)

# osgrt-bench's scaling mode end to end on tiny sizes (the bench needs the fork's OSMesa setup).
if(TARGET osgrt_bench_scaling)
  osgrt_add_test(NAME embree.scaling_mode_smoke
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/scaling_mode_smoke.sh" $<TARGET_FILE:osgrt-bench>
            "${CMAKE_CURRENT_BINARY_DIR}/scaling-smoke"
    NEEDS_FORK LABELS embree TIMEOUT 300)
endif()
