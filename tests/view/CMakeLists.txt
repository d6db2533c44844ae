# osgrt-view (label "view"): the logic without a window, bad input, and the window on a private
# Xvfb server driven by xdotool (XVFB_VIEWER: one at a time, see tests/CMakeLists.txt).
set(here "${CMAKE_CURRENT_SOURCE_DIR}")

# Sanitized builds: glfwTerminate() closes the X display or EGL display, and Mesa then unloads
# its driver (swrast_dri.so) while blocks it allocated are still referenced from its globals;
# LeakSanitizer at exit sees them unreferenced, from an unloaded "<unknown module>" that no
# suppression can name. Preloading the driver keeps it mapped, so they stay reachable (and a
# leak of osgrt-view's own is still reported). On Wayland the same holds for Mesa's EGL vendor
# library, which GLVND's libEGL unloads at eglTerminate. libasan must come first in LD_PRELOAD.
set(view_env "")
set(wayland_env "")
if(OSGRT_SANITIZE)
  find_file(OSGRT_MESA_SWRAST_DRIVER swrast_dri.so
    PATHS /usr/lib/x86_64-linux-gnu/dri /usr/lib64/dri /usr/lib/dri NO_DEFAULT_PATH)
  find_file(OSGRT_MESA_EGL_VENDOR libEGL_mesa.so.0
    PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
  if(OSGRT_MESA_SWRAST_DRIVER AND OSGRT_MESA_EGL_VENDOR)
    set(view_env "OSGRT_VIEW_PRELOAD=${OSGRT_SANITIZER_PRELOAD}:${OSGRT_MESA_SWRAST_DRIVER}")
    set(wayland_env "${view_env}:${OSGRT_MESA_EGL_VENDOR}")
  endif()
endif()

add_executable(view_logic_check view_logic_check.cpp)
target_link_libraries(view_logic_check PRIVATE osgrt_view_logic)
osgrt_add_test(NAME view_drop_keys_and_options COMMAND view_logic_check LABELS view)

osgrt_add_test(NAME view_refuses_bad_input
  COMMAND sh "${here}/view_refuses_bad_input.sh" $<TARGET_FILE:osgrt-view> LABELS view TIMEOUT 120)
osgrt_add_test(NAME view_uses_window_gl_not_osmesa
  COMMAND sh "${here}/view_uses_window_gl_not_osmesa.sh" $<TARGET_FILE:osgrt-view>
  XVFB_VIEWER ENVIRONMENT ${view_env} LABELS view TIMEOUT 90)
osgrt_add_test(NAME view_first_frame_matches_render NEEDS_FORK
  COMMAND sh "${here}/view_first_frame_matches_render.sh"
  XVFB_VIEWER ENVIRONMENT ${view_env} LABELS view TIMEOUT 120)
# 'c' screenshots need the fork's ScreenCaptureHandler (OSG_SCREEN_CAPTURE_FILE) and EXR writer.
foreach(case keys depth drag resize fullscreen events drop close)
  osgrt_add_test(NAME view_x11_${case} NEEDS_FORK
    COMMAND sh "${here}/view-x11.sh" ${case}
    XVFB_VIEWER ENVIRONMENT ${view_env} LABELS view TIMEOUT 120)
endforeach()
# Wayland: a private headless weston per test; they share nothing with Xvfb but the CPU, and
# run one at a time with the Xvfb viewers for the same reason as those.
osgrt_add_test(NAME view_wayland_match NEEDS_FORK
  COMMAND sh "${here}/view-wayland.sh" match
  XVFB_VIEWER ENVIRONMENT ${wayland_env} LABELS view TIMEOUT 120)
# Wayland with real input: weston on its X11 backend inside a private Xvfb, so it has a seat;
# xdotool's keys and pointer reach osgrt-view through GLFW's Wayland keyboard and pointer code.
foreach(case keys fullscreen drag scale2)
  osgrt_add_test(NAME view_wayland_input_${case} NEEDS_FORK
    COMMAND sh "${here}/view-wayland-input.sh" ${case}
    XVFB_VIEWER ENVIRONMENT ${wayland_env} LABELS view TIMEOUT 120)
endforeach()
