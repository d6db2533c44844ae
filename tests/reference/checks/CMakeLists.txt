# Tests of the reference renderer and the image comparison (label "reference"). Each C++ test
# renders scenes built in code in process and checks pixels against values computed by hand in
# the test; the shell tests drive the command-line tools.

add_library(osgrt_reference_checks STATIC
  ReferenceChecks.cpp
  TestScenes.cpp)
target_include_directories(osgrt_reference_checks PUBLIC
  "${PROJECT_SOURCE_DIR}/tests/collect")
target_link_libraries(osgrt_reference_checks PUBLIC osgrt_reference_tracer osgrt_scene_building)

set(in_process_tests
  directional_light_lambert_phong_local_and_infinite_viewer
  point_and_spot_light_attenuation_over_plane
  lit_sphere_matches_analytic_normals
  mirror_blends_emissive_wall_front_and_back
  facing_mirrors_sum_geometric_series
  supersampling_averages_pixel_area
  primary_rays_follow_osgviewer_camera
  texture_sampling_and_texenv_follow_gl_tables)
foreach(test IN LISTS in_process_tests)
  add_executable(reference_${test} ${test}.cpp)
  target_link_libraries(reference_${test} PRIVATE osgrt_reference_checks)
  osgrt_add_test(NAME reference.${test} COMMAND reference_${test} LABELS reference TIMEOUT 120)
endforeach()

# The tracer's texture sampler against the pack tests' GL sampling reference (which the GLSL is
# held to) and hand-worked values, NEAREST and LINEAR.
add_executable(reference_texture_samplers_honour_nearest_and_linear
  texture_samplers_honour_nearest_and_linear.cpp)
target_link_libraries(reference_texture_samplers_honour_nearest_and_linear PRIVATE
  osgrt_reference_checks osgrt_pack_test_support)
osgrt_add_test(NAME reference.texture_samplers_honour_nearest_and_linear
  COMMAND reference_texture_samplers_honour_nearest_and_linear LABELS reference pack TIMEOUT 60)

set(work "${CMAKE_CURRENT_BINARY_DIR}/work")
file(MAKE_DIRECTORY "${work}")

add_executable(reference_image_metrics_measure_known_perturbation
  image_metrics_measure_known_perturbation.cpp)
target_link_libraries(reference_image_metrics_measure_known_perturbation
  PRIVATE osgrt_reference_checks)
osgrt_add_test(NAME reference.image_metrics_measure_known_perturbation
  COMMAND reference_image_metrics_measure_known_perturbation "${work}"
  LABELS reference TIMEOUT 60)

add_executable(write_diff_fixtures write_diff_fixtures.cpp)
target_link_libraries(write_diff_fixtures PRIVATE osgrt_reference_image)
osgrt_add_test(NAME reference.osgrt_diff_exit_status_and_diff_image
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/osgrt_diff_exit_status_and_diff_image.sh"
    $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:write_diff_fixtures> "${work}/diff"
  LABELS reference TIMEOUT 60)
# --png-dir, the report's previews, read back by OpenImageIO (openimageio-tools).
osgrt_add_test(NAME reference.osgrt_diff_png_previews
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/osgrt_diff_png_previews.sh"
    $<TARGET_FILE:osgrt-diff> "${work}/png-previews"
  LABELS reference TIMEOUT 60)

# osgrt-diff --report: the one-comparison page with its previews, loaded in headless Chromium.
osgrt_add_test(NAME reference.osgrt_diff_report_page NEEDS_FORK
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/osgrt_diff_report_page.sh" $<TARGET_FILE:osgrt-diff>
    $<TARGET_FILE:osgrt-render> "${PROJECT_SOURCE_DIR}/scenes" "${work}/report-page"
  LABELS reference TIMEOUT 180)

# osgrt-reference's command line on a bundled scene: files written, top row first, upright.
add_executable(capture_triangle_upright_check capture_triangle_upright_check.cpp)
target_link_libraries(capture_triangle_upright_check PRIVATE osgrt_reference_checks)
set(triangle_work "${work}/capture-triangle")
osgrt_add_test(NAME reference.cli_renders_capture_triangle_upright
  COMMAND sh -c "mkdir -p '${triangle_work}' && \"$1\" capture-triangle.obj --home --size 64x48 -o '${triangle_work}/image.exr' --first-hit '${triangle_work}/hit.exr' --mask '${triangle_work}/mask.exr' && \"$2\" '${triangle_work}/image.exr' '${triangle_work}/hit.exr' '${triangle_work}/mask.exr'"
    sh $<TARGET_FILE:osgrt-reference> $<TARGET_FILE:capture_triangle_upright_check>
  LABELS reference TIMEOUT 60)

# The reference against the rasterizer on scenes where both must agree: camera, projection,
# pixel centres and row order (unlit scene, with negative controls), light placement and the
# lighting equation (flat-lit scene). osgrt-render writes EXR only through the fork's exr plugin.
foreach(scene visibility flat_lit)
  add_executable(make_${scene}_scene make_${scene}_scene.cpp)
  target_link_libraries(make_${scene}_scene PRIVATE osgrt_reference_checks)
endforeach()
set(against_rasterizer
  sh "${CMAKE_CURRENT_SOURCE_DIR}/reference_matches_rasterizer.sh"
  $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-reference> $<TARGET_FILE:osgrt-diff>)
osgrt_add_test(NAME reference.reference_matches_rasterizer_visibility NEEDS_FORK
  COMMAND ${against_rasterizer} $<TARGET_FILE:make_visibility_scene> "${work}/visibility"
    --controls
  LABELS reference TIMEOUT 300)
osgrt_add_test(NAME reference.reference_matches_rasterizer_flat_lighting NEEDS_FORK
  COMMAND ${against_rasterizer} $<TARGET_FILE:make_flat_lit_scene> "${work}/flat-lit"
    --max-abs-p99 0.002
  LABELS reference TIMEOUT 300)

# osgrt-reference refuses bad input with a distinct status and a message.
function(reference_cli_failure_test name exit_code pattern)
  osgrt_add_test(NAME reference.${name}
    COMMAND sh "${PROJECT_SOURCE_DIR}/tests/gl/expect_failure.sh" ${exit_code} "${pattern}"
      $<TARGET_FILE:osgrt-reference> ${ARGN}
    LABELS reference cli)
endfunction()
set(lit_quad "${PROJECT_SOURCE_DIR}/scenes/lit-quad.osgt")
reference_cli_failure_test(cli_rejects_missing_scene 3
  "cannot read a scene from '.*no-such-scene\\.osgt'" "${work}/no-such-scene.osgt" -o "${work}/x.exr")
reference_cli_failure_test(cli_rejects_raytrace_wrapper 2
  "give the model without '\\.raytrace'" "${lit_quad}.raytrace" -o "${work}/x.exr")
reference_cli_failure_test(cli_rejects_depth_beyond_limit 2
  "bad --depth '65': expected a whole number in 0\\.\\.64" "${lit_quad}" -o "${work}/x.exr" --depth 65)
reference_cli_failure_test(cli_requires_an_output 2 "no output given" "${lit_quad}")
reference_cli_failure_test(cli_rejects_non_square_spp 2
  "bad --spp '8': expected a square number of samples per pixel in 1\\.\\.1024" "${lit_quad}" -o "${work}/x.exr" --spp 8)
reference_cli_failure_test(cli_rejects_spp_beyond_limit 2
  "bad --spp '2048': expected a square number" "${lit_quad}" -o "${work}/x.exr" --spp 2048)
reference_cli_failure_test(cli_rejects_malformed_reflect_rule 2
  "reflect=mirror" "${lit_quad}" -o "${work}/x.exr" -O "reflect=mirror")
reference_cli_failure_test(cli_reports_unwritable_output 7
  "cannot write '.*no-such-directory/x\\.exr'" "${lit_quad}" -o "${work}/no-such-directory/x.exr")

# osgrt-diff against OpenImageIO's idiff (openimageio-tools) on pairs built to sit exactly on and
# one float step past each threshold, in half EXR, float EXR and 8-bit PNG (PNG through osgDB).
add_executable(write_idiff_boundary_set write_idiff_boundary_set.cpp)
target_link_libraries(write_idiff_boundary_set PRIVATE osgrt_reference_image osgRaytrace::osg)
osgrt_add_test(NAME reference.osgrt_diff_agrees_with_idiff
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/osgrt_diff_agrees_with_idiff.sh"
    $<TARGET_FILE:osgrt-diff> $<TARGET_FILE:write_idiff_boundary_set> "${work}/idiff-boundaries"
  LABELS reference TIMEOUT 300)
