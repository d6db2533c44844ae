# osgrt-view (label "view"): the logic without a window, bad input, and the window on a private
# Xvfb server driven by xdotool (XVFB_VIEWER: one at a time, see tests/CMakeLists.txt).
set(here "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(view_logic_check view_logic_check.cpp)
target_link_libraries(view_logic_check PRIVATE osgrt_view_logic)
osgrt_add_test(NAME view_drop_keys_and_options COMMAND view_logic_check LABELS view)

osgrt_add_test(NAME view_refuses_bad_input
  COMMAND sh "${here}/view_refuses_bad_input.sh" $<TARGET_FILE:osgrt-view> LABELS view TIMEOUT 120)
osgrt_add_test(NAME view_uses_window_gl_not_osmesa
  COMMAND sh "${here}/view_uses_window_gl_not_osmesa.sh" $<TARGET_FILE:osgrt-view>
  XVFB_VIEWER LABELS view TIMEOUT 90)
osgrt_add_test(NAME view_first_frame_matches_render NEEDS_FORK
  COMMAND sh "${here}/view_first_frame_matches_render.sh"
  XVFB_VIEWER LABELS view TIMEOUT 120)
# 'c' screenshots need the fork's ScreenCaptureHandler (OSG_SCREEN_CAPTURE_FILE) and EXR writer.
foreach(case keys depth drag resize fullscreen events)
  osgrt_add_test(NAME view_x11_${case} NEEDS_FORK
    COMMAND sh "${here}/view-x11.sh" ${case}
    XVFB_VIEWER LABELS view TIMEOUT 120)
endforeach()
# Wayland: a private headless weston per test; they share nothing with Xvfb but the CPU, and
# run one at a time with the Xvfb viewers for the same reason as those.
foreach(case match scale2 fullscreen)
  osgrt_add_test(NAME view_wayland_${case} NEEDS_FORK
    COMMAND sh "${here}/view-wayland.sh" ${case}
    XVFB_VIEWER LABELS view TIMEOUT 120)
endforeach()
