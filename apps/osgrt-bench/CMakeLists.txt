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
  Spread.cpp
  TimedRender.cpp)
target_compile_definitions(osgrt_bench PRIVATE
  OSGRT_BENCH_SCENE_FOLDER="${PROJECT_SOURCE_DIR}/scenes"
  OSGRT_BENCH_VIEWS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/scene-views.txt")
target_include_directories(osgrt_bench PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# No backend: the executable linking osgrt_bench brings one (osgRaytrace::headless or
# osgRaytrace::headless_egl) and with it setUpHeadlessViewer() (see headless/CMakeLists.txt).
target_link_libraries(osgrt_bench PUBLIC osgRaytrace::headless_backend osgRaytrace::headless_common
                                         osgRaytrace::cli
                                         osgrt_reference_tracer osgRaytrace::graph)

# The scaling measurement: the scaling scene's sizes against the Embree anchor.
if(TARGET osgrt_embree_anchor)
  add_library(osgrt_bench_scaling STATIC
    GpuReflectionRays.cpp ScalingAccelerations.cpp ScalingBench.cpp ScalingReport.cpp)
  target_link_libraries(osgrt_bench_scaling PUBLIC osgrt_bench osgRaytrace::embree_anchor
                                                   osgrt_scene_building osgRaytrace::pack)
endif()

set(bench_libraries osgrt_bench)
if(TARGET osgrt_bench_scaling)
  set(bench_libraries osgrt_bench_scaling)
endif()
# osgrt-bench (the front, --backend), osgrt-bench-osmesa and osgrt-bench-egl.
osgrt_add_headless_executable(NAME osgrt-bench INSTALL SOURCES main.cpp LINK ${bench_libraries})
if(TARGET osgrt_bench_scaling)
  target_compile_definitions(osgrt-bench_parts PRIVATE OSGRT_BENCH_HAS_SCALING=1)
endif()
