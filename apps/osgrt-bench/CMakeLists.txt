# osgrt-bench: speed against accuracy of the reflection pass. It compares with the CPU
# reference tracer (reference/tracer), so it needs OpenEXR 3 like the reference does.
if(NOT TARGET osgrt_reference_tracer)
  message(STATUS "osgrt-bench is not built: it needs the reference tracer (OpenEXR 3)")
  return()
endif()

# The measuring parts, also used by the plugin's debug-output test.
add_library(osgrt_bench STATIC
  Accuracy.cpp
  BenchOptions.cpp
  BenchReport.cpp
  GpuPassTimer.cpp
  MachineInfo.cpp
  ReportFormat.cpp
  SceneViews.cpp
  SideBySide.cpp
  Spread.cpp
  TimedRender.cpp
  TraversalCounts.cpp)
target_compile_definitions(osgrt_bench PRIVATE
  OSGRT_BENCH_SCENE_FOLDER="${PROJECT_SOURCE_DIR}/scenes"
  OSGRT_BENCH_VIEWS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/scene-views.txt")
target_include_directories(osgrt_bench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# No backend: the executable linking osgrt_bench brings one (osgRaytrace::headless or
# osgRaytrace::headless_egl) and with it setUpHeadlessViewer() (see headless/CMakeLists.txt).
target_link_libraries(osgrt_bench PUBLIC osgRaytrace::headless_backend osgRaytrace::headless_common
                                         osgRaytrace::cli
                                         osgrt_reference_tracer osgRaytrace::graph)

# The scaling measurement: the scaling scene's sizes against the Embree anchor where Embree is
# found, else without it (the anchor's columns then 0). SCALING_SOURCES are compiled into
# osgrt_bench_scaling_<name>.
set(scaling_sources
  GpuReflectionRays.cpp PixelTilePackets.cpp ScalingAccelerations.cpp ScalingBench.cpp
  ScalingRepeats.cpp ScalingReport.cpp)
function(osgrt_add_bench_scaling name)
  add_library(${name} STATIC ${scaling_sources})
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/apps/embree-anchor")
  target_link_libraries(${name} PUBLIC osgrt_bench osgrt_scene_building osgRaytrace::pack)
endfunction()
osgrt_add_bench_scaling(osgrt_bench_scaling)
if(TARGET osgrt_embree_anchor)
  target_link_libraries(osgrt_bench_scaling PUBLIC osgRaytrace::embree_anchor)
  target_compile_definitions(osgrt_bench_scaling PRIVATE OSGRT_BENCH_HAS_EMBREE=1)
endif()

# osgrt-bench (the front, --backend), osgrt-bench-osmesa and osgrt-bench-egl.
osgrt_add_headless_executable(NAME osgrt-bench INSTALL SOURCES main.cpp LINK osgrt_bench_scaling)
target_compile_definitions(osgrt-bench_parts PRIVATE OSGRT_BENCH_HAS_SCALING=1)

# The EGL executable once more without Embree, whose library alone is 44 MB, for the GPU
# machine's bundle (tools/device-bundle.sh): a GPU run needs no CPU anchor.
if(TARGET osgrt_embree_anchor)
  osgrt_add_bench_scaling(osgrt_bench_scaling_no_embree)
  add_executable(osgrt-bench-egl-no-embree $<TARGET_OBJECTS:osgrt-bench_parts>)
  set_target_properties(osgrt-bench-egl-no-embree PROPERTIES
    OSGRT_HEADLESS_BACKEND osgRaytrace::headless_egl)
  target_link_libraries(osgrt-bench-egl-no-embree PRIVATE osgRaytrace::headless_egl
                                                          osgrt_bench_scaling_no_embree)
endif()
