# Tests of headless rendering, osgrt-render and OSG's texture-buffer handling.

set(lit_quad "${PROJECT_SOURCE_DIR}/scenes/lit-quad.osgt")
set(work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(system_libosg "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libosg.so.161")

# Either backend: the executable chooses (OSGRT_HEADLESS_BACKEND, headless/CMakeLists.txt).
add_library(osgrt_test_full_viewport STATIC FullViewportViewer.cpp)
target_link_libraries(osgrt_test_full_viewport PUBLIC osgRaytrace::headless_backend
                                                      osgRaytrace::headless_common)

# Pixels of osg::Images, and their comparison by reference/image's metrics.
add_library(osgrt_test_image_pixels STATIC ImagePixels.cpp)
target_link_libraries(osgrt_test_image_pixels PUBLIC osgRaytrace::osg osgrt_image_metrics)

add_executable(texture_buffer_no_gl_errors texture_buffer_no_gl_errors.cpp)
target_link_libraries(texture_buffer_no_gl_errors PRIVATE osgrt_test_full_viewport ${CMAKE_DL_LIBS})

add_executable(gl_texture_buffer_constants_upstream gl_texture_buffer_constants_upstream.cpp)
target_link_libraries(gl_texture_buffer_constants_upstream PRIVATE osgRaytrace::osg)

add_executable(osmesa_context_follows_resize osmesa_context_follows_resize.cpp)
target_link_libraries(osmesa_context_follows_resize PRIVATE osgrt_test_full_viewport)

add_executable(float_readback_keeps_values_outside_0_1 float_readback_keeps_values_outside_0_1.cpp)
target_link_libraries(float_readback_keeps_values_outside_0_1 PRIVATE osgrt_test_full_viewport)
# These three test OSMesa's context.
set_target_properties(texture_buffer_no_gl_errors osmesa_context_follows_resize
  float_readback_keeps_values_outside_0_1 PROPERTIES OSGRT_HEADLESS_BACKEND osgRaytrace::headless)

add_executable(image_foreground_check image_foreground_check.cpp)
target_link_libraries(image_foreground_check PRIVATE osgrt_test_image_pixels)

add_executable(image_difference_check image_difference_check.cpp)
target_link_libraries(image_difference_check PRIVATE osgrt_test_image_pixels)

add_executable(lit_quad_check lit_quad_check.cpp)
target_link_libraries(lit_quad_check PRIVATE osgrt_test_image_pixels)

# --- TextureBuffer: binds, and raises GL errors only on stock OSG ---------------------------
osgrt_add_test(NAME texture_buffer_no_gl_errors NEEDS_FORK
  COMMAND texture_buffer_no_gl_errors --expect fixed
  LABELS gl)
# The same binary on Debian's libosg: LD_LIBRARY_PATH beats the fork's RUNPATH, and the two share
# SONAME and ABI. A system-OSG build runs on Debian's libosg anyway.
if(OSGRT_HAVE_FORK)
  set(stock_environment
    "LD_LIBRARY_PATH=/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}"
    "OSG_LIBRARY_PATH=/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}")
else()
  set(stock_environment "")
endif()
osgrt_add_test(NAME texture_buffer_stock_osg_reports_gl_error
  COMMAND texture_buffer_no_gl_errors --expect stock-bug --expect-osg-library "${system_libosg}"
  ENVIRONMENT ${stock_environment}
  LABELS gl)

if(OSGRT_HAVE_FORK)
  set(texture_mode_expectation fixed)
else()
  set(texture_mode_expectation stock-bug)
endif()
osgrt_add_test(NAME gl_texture_buffer_constants_upstream
  COMMAND gl_texture_buffer_constants_upstream --expect ${texture_mode_expectation})

# --- osgrt-render renders through OSMesa and gets the lighting right -------------------------
osgrt_add_test(NAME headless_renders_through_osmesa
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/headless_renders_through_osmesa.sh"
    $<TARGET_FILE:osgrt-render-osmesa> $<TARGET_FILE:image_foreground_check> "${lit_quad}"
    "${work}/headless"
  LABELS gl)

# Each backend's GL calls reach its own library (osgrt-render-osmesa: libOSMesa, -egl: GLVND's
# libGL and Mesa's EGL), by NEEDED entries and by the library LD_DEBUG binds glDrawArrays to.
set(own_gl_command sh "${CMAKE_CURRENT_SOURCE_DIR}/headless_backends_reach_their_own_gl.sh"
    $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_foreground_check> "${lit_quad}"
    "${work}/own-gl")
osgrt_add_test(NAME headless_backends_reach_their_own_gl COMMAND ${own_gl_command} LABELS gl)
# With libOSMesa preloaded into the egl executable (the trap), the bindings must give it away;
# on Mesa the pixels cannot: libOSMesa and Mesa's EGL share libglapi's dispatch.
osgrt_add_mutation_test(NAME mutation.headless_backends_reach_their_own_gl.preload_osmesa
  ENV "OSGRT_BACKEND_TEST_MUTATION=preload-osmesa"
  EXPECT "^FAIL: --backend egl: libosg's glDrawArrays is bound to .*libOSMesa"
         "^FAIL: --backend egl: the process loads libOSMesa"
  REJECT "^FAIL: --backend osmesa"
  COMMAND ${own_gl_command})

# Both backends render every bundled scene (animated-shapes at a pose 1.2 s in) alike
# (osgrt-diff needs OpenEXR 3, like the reference renderer).
if(TARGET osgrt-diff)
  set(alike_command sh "${CMAKE_CURRENT_SOURCE_DIR}/headless_backends_render_alike.sh"
      $<TARGET_FILE:osgrt-render> $<TARGET_FILE:osgrt-diff> "${PROJECT_SOURCE_DIR}/scenes"
      "${work}/backends-alike")
  osgrt_add_test(NAME headless_backends_render_alike COMMAND ${alike_command} NEEDS_FORK LABELS gl)
  osgrt_add_mutation_test(NAME mutation.headless_backends_render_alike.egl_later_frame
    ENV "OSGRT_BACKEND_TEST_MUTATION=egl-later-frame"
    EXPECT "^FAIL: animated-shapes: egl differs from osmesa"
    REJECT "^FAIL: (default|cornell-box):"
    COMMAND ${alike_command} NEEDS_FORK)
endif()

osgrt_add_test(NAME lit_quad_matches_analytic_lighting NEEDS_FORK
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/lit_quad_matches_analytic_lighting.sh"
    $<TARGET_FILE:osgrt-render> $<TARGET_FILE:lit_quad_check> "${lit_quad}"
    "${work}/lit-quad/lit-quad.exr" 0,-4,0 0,0,0
  LABELS gl)
osgrt_add_test(NAME osmesa_context_follows_resize
  COMMAND osmesa_context_follows_resize
  LABELS gl)
osgrt_add_test(NAME float_readback_keeps_values_outside_0_1
  COMMAND float_readback_keeps_values_outside_0_1
  LABELS gl)
# The 8-bit preview path needs no exr plugin, so it also runs on the system OSG.
osgrt_add_test(NAME lit_quad_preview_matches_analytic_lighting
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/lit_quad_matches_analytic_lighting.sh"
    $<TARGET_FILE:osgrt-render> $<TARGET_FILE:lit_quad_check> "${lit_quad}"
    "${work}/lit-quad/lit-quad-preview.png" 0,-4,0 0,0,0
  LABELS gl)

# Baselines stay valid: the same render twice, beside two others and on one llvmpipe thread.
osgrt_add_test(NAME osgrt_render_is_deterministic NEEDS_FORK
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/render_is_deterministic.sh"
    $<TARGET_FILE:osgrt-render> "${PROJECT_SOURCE_DIR}/scenes/default.osgt.raytrace"
    "${work}/deterministic"
  LABELS gl)

# A pseudo-loader name: the rot plugin tilts the quad 30 degrees about X, so N.L = cos 30.
osgrt_add_test(NAME osgrt_render_reads_pseudo_loader_names
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/lit_quad_matches_analytic_lighting.sh"
    $<TARGET_FILE:osgrt-render> $<TARGET_FILE:lit_quad_check> "${lit_quad}.30,0,0.rot"
    "${work}/lit-quad/lit-quad-tilted.png" 0,-4,0 0,0,0
  LABELS gl)

# osgviewer's own screenshot is the reference for --home (needs the fork's capture patch and exr
# plugin, Xvfb and xdotool). viewer-capture.sh belongs to tests/fork.
foreach(scene lit-quad.osgt cow.osgt)
  string(REGEX REPLACE "\\..*" "" scene_name "${scene}")
  string(REPLACE "-" "_" scene_name "${scene_name}")
  osgrt_add_test(NAME osgrt_render_home_view_matches_osgviewer_${scene_name} NEEDS_FORK
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/home_view_matches_osgviewer.sh"
      "${OSGRT_OSG_BINDIR}/osgviewer" "${PROJECT_SOURCE_DIR}/tests/fork/viewer-capture.sh"
      $<TARGET_FILE:osgrt-render> $<TARGET_FILE:image_difference_check> ${scene}
      "${work}/home-view-${scene_name}"
    ENVIRONMENT "OSG_FILE_PATH=${PROJECT_SOURCE_DIR}/scenes:${PROJECT_SOURCE_DIR}/../shared/osg-data"
    TIMEOUT 120
    XVFB_VIEWER LABELS gl)
endforeach()

# --- osgrt-render refuses bad input with a distinct status and a message -------------------
function(osgrt_render_failure_test name exit_code pattern)
  osgrt_add_test(NAME ${name}
    COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh" ${exit_code} "${pattern}"
      $<TARGET_FILE:osgrt-render> ${ARGN}
    LABELS cli)
endfunction()

osgrt_render_failure_test(osgrt_render_rejects_missing_file 3
  "cannot read '.*no-such-scene\\.osgt': file not found"
  "${work}/no-such-scene.osgt")
osgrt_render_failure_test(osgrt_render_rejects_non_scene 4
  "cannot read '.*not-a-scene\\.osgt': it loads as nothing"
  "${CMAKE_CURRENT_SOURCE_DIR}/data/not-a-scene.osgt")
osgrt_render_failure_test(osgrt_render_rejects_size_0x0 2
  "bad --size '0x0': width and height must each be in 1\\.\\.16384"
  "${lit_quad}" --size 0x0)
osgrt_render_failure_test(osgrt_render_rejects_size_99999x10 2
  "bad --size '99999x10': width and height must each be in 1\\.\\.16384"
  "${lit_quad}" --size 99999x10)
osgrt_render_failure_test(osgrt_render_rejects_malformed_size 2
  "bad --size '640by480': expected WIDTHxHEIGHT"
  "${lit_quad}" --size 640by480)
osgrt_render_failure_test(osgrt_render_rejects_malformed_camera 2
  "bad --camera '1,2,3': expected 9 comma-separated numbers"
  "${lit_quad}" --camera 1,2,3)
osgrt_render_failure_test(osgrt_render_rejects_zero_frames 2
  "bad --frames '0': expected a whole number in 1\\.\\.100000"
  "${lit_quad}" --frames 0)
osgrt_render_failure_test(osgrt_render_rejects_negative_frame_time 2
  "bad --frame-time '-1': expected seconds >= 0"
  "${lit_quad}" --frame-time -1)
osgrt_render_failure_test(osgrt_render_reports_unavailable_gl_version 5
  "cannot create the offscreen OpenGL context: .*OpenGL 9\\.9 compatibility-profile"
  "${lit_quad}" --gl 9.9)
osgrt_render_failure_test(osgrt_render_egl_reports_unavailable_gl_version 5
  "cannot create the offscreen OpenGL context: eglCreateContext could not create an OpenGL 9\\.9 compatibility-profile"
  "${lit_quad}" --gl 9.9 --backend egl)
osgrt_render_failure_test(osgrt_render_egl_rejects_unknown_device 5
  "cannot create the offscreen OpenGL context: .*OSGRT_EGL_DEVICE='99' names no EGL device: EGL lists [0-9]+"
  "${lit_quad}" --backend egl)
set_property(TEST osgrt_render_egl_rejects_unknown_device APPEND PROPERTY
  ENVIRONMENT "OSGRT_EGL_DEVICE=99")
# Mesa's "FC" override makes it answer a compatibility-profile request with a core-profile
# context, as a driver offering only the core profile would.
osgrt_render_failure_test(osgrt_render_egl_refuses_core_profile_context 5
  "cannot use the offscreen OpenGL 4\\.5 context: EGL gave a context without the compatibility profile .*fixed-function"
  "${lit_quad}" --backend egl -o "${work}/never-written-core.exr")
set_property(TEST osgrt_render_egl_refuses_core_profile_context APPEND PROPERTY
  ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=4.5FC")
osgrt_render_failure_test(osgrt_render_rejects_unknown_backend 2
  "^osgrt-render: --backend: 'vulkan' is not auto, osmesa or egl \\(see osgrt-render --help\\)$"
  "${lit_quad}" --backend vulkan)
osgrt_render_failure_test(osgrt_render_rejects_unknown_backend_variable 2
  "^osgrt-render: OSGRT_BACKEND='gles' is not auto, osmesa or egl$" "${lit_quad}")
set_property(TEST osgrt_render_rejects_unknown_backend_variable APPEND PROPERTY
  ENVIRONMENT "OSGRT_BACKEND=gles")
osgrt_render_failure_test(osgrt_render_strict_fails_on_gl_errors 8
  "--strict: OSG detected [1-9][0-9]* OpenGL error"
  "${CMAKE_CURRENT_SOURCE_DIR}/data/gl-error-quad.osgt" --strict)
# Outputs that cannot be written (exit 7), each named with its problem: a name with no extension
# to choose a format by (-o and --png), a missing directory and a path that is a directory (the
# test makes it; it must still be there afterwards: a failed write removes a partial file, never
# a directory) are refused before the render; on the fork a path below /proc, which even root
# cannot create a file in, fails when the exr plugin writes.
osgrt_render_failure_test(osgrt_render_rejects_output_without_extension 7
  "cannot write '.*/no-extension': it has no file extension to choose an image format"
  "${lit_quad}" -o "${work}/no-extension")
osgrt_render_failure_test(osgrt_render_rejects_preview_without_extension 7
  "cannot write '.*/no-extension': it has no file extension to choose an image format"
  "${lit_quad}" --png "${work}/no-extension")
osgrt_render_failure_test(osgrt_render_rejects_output_in_missing_directory 7
  "cannot write '.*/no-such-directory/x\\.exr': directory '.*/no-such-directory' does not exist"
  "${lit_quad}" -o "${work}/no-such-directory/x.exr")
osgrt_add_test(NAME osgrt_render_rejects_output_that_is_a_directory
  COMMAND sh -c "mkdir -p \"$1\" && sh \"$0\" 7 \"cannot write '.*/a-directory\\\\.png': it is a directory\" \"$2\" \"$3\" --png \"$1\" && test -d \"$1\""
    "${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh" "${work}/a-directory.png"
    $<TARGET_FILE:osgrt-render> "${lit_quad}"
  LABELS cli)
osgrt_add_test(NAME osgrt_render_reports_output_it_cannot_create NEEDS_FORK
  COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh" 7
    "cannot write '/proc/osgrt-render-cannot-create-this\\.exr': exr: cannot open .* for writing$"
    $<TARGET_FILE:osgrt-render> "${lit_quad}" -o /proc/osgrt-render-cannot-create-this.exr
  LABELS cli)
if(NOT EXISTS "${OSGRT_OSG_PLUGINDIR}/osgdb_exr.so")
  osgrt_render_failure_test(osgrt_render_reports_missing_exr_plugin 7
    "cannot write '.*\\.exr': no OpenSceneGraph plugin for '\\.exr' files"
    "${lit_quad}" -o "${work}/no-plugin.exr")
endif()
# Loading GLVND's libGL first reproduces the trap headless/CMakeLists.txt avoids: GL calls hit
# stubs without a context. osgrt-render must refuse instead of writing a black image.
set(glvnd_libgl "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libGL.so.1")
if(EXISTS "${glvnd_libgl}")
  osgrt_render_failure_test(osgrt_render_refuses_gl_calls_not_reaching_osmesa 5
    "GL calls do not reach it"
    "${lit_quad}" --png "${work}/never-written.png")
  set_property(TEST osgrt_render_refuses_gl_calls_not_reaching_osmesa APPEND PROPERTY
    ENVIRONMENT "LD_PRELOAD=${glvnd_libgl}")
  if(OSGRT_SANITIZER_PRELOAD)
    # The ASan runtime must come first, and the preload reaches the test's shell too, whose
    # leaks at exit are not the project's: leak checking off for this one test.
    set_property(TEST osgrt_render_refuses_gl_calls_not_reaching_osmesa APPEND PROPERTY
      ENVIRONMENT "LD_PRELOAD=${OSGRT_SANITIZER_PRELOAD} ${glvnd_libgl}"
                  "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
