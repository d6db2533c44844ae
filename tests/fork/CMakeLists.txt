# Tests that prove the OpenSceneGraph fork's patches (osg-patches/) apply cleanly, keep
# Debian's ABI, and change what they claim, next to tests that show the stock behaviour.

foreach(tool exr_roundtrip_check exr_screenshot_check exr_8bit_write_probe osg_reader_probe)
  add_executable(${tool} ${tool}.cpp)
  target_link_libraries(${tool} PRIVATE osgRaytrace::osg ${CMAKE_DL_LIBS})
endforeach()
# The probes run against either OSG, chosen by LD_LIBRARY_PATH, so they get no RPATH.
set_target_properties(exr_8bit_write_probe osg_reader_probe PROPERTIES SKIP_BUILD_RPATH ON)

set(here "${CMAKE_CURRENT_SOURCE_DIR}")

osgrt_add_test(NAME patch_series_applies_to_pristine_3_6_5
  COMMAND sh "${here}/patch_series_applies.sh" pristine
  LABELS fork TIMEOUT 120)
osgrt_add_test(NAME patch_series_applies_on_debian_series
  COMMAND sh "${here}/patch_series_applies.sh" debian
  LABELS fork TIMEOUT 120)
osgrt_add_test(NAME every_patch_has_a_test
  COMMAND sh "${here}/every_patch_has_a_test.sh"
  LABELS fork TIMEOUT 30)

osgrt_add_test(NAME exr_roundtrip_float_and_8bit NEEDS_FORK
  COMMAND $<TARGET_FILE:exr_roundtrip_check> "${CMAKE_CURRENT_BINARY_DIR}/exr_roundtrip_work"
  LABELS fork TIMEOUT 60)
osgrt_add_test(NAME exr_plugin_missing_or_broken_on_stock_osg
  COMMAND sh "${here}/exr_plugin_missing_or_broken_on_stock_osg.sh"
          $<TARGET_FILE:exr_8bit_write_probe>
  LABELS fork TIMEOUT 60)

osgrt_add_test(NAME osg_readers_refuse_hostile_files
  COMMAND sh "${here}/osg_readers_refuse_hostile_files.sh" $<TARGET_FILE:osg_reader_probe>
  LABELS fork TIMEOUT 400)

osgrt_add_test(NAME fork_abi_matches_debian NEEDS_FORK
  COMMAND sh "${here}/fork_abi_matches_debian.sh"
  LABELS fork TIMEOUT 120)

osgrt_add_test(NAME xvfb_server_survives_client_churn
  COMMAND sh "${here}/xvfb_server_survives_client_churn.sh"
  XVFB_VIEWER LABELS fork TIMEOUT 120)
osgrt_add_test(NAME osgviewer_xvfb_screenshot_exr NEEDS_FORK
  COMMAND sh "${here}/osgviewer_xvfb_screenshot_exr.sh" $<TARGET_FILE:exr_screenshot_check>
  XVFB_VIEWER LABELS fork TIMEOUT 90)
osgrt_add_test(NAME stock_osgviewer_ignores_screen_capture_file
  COMMAND sh "${here}/stock_osgviewer_ignores_screen_capture_file.sh"
  XVFB_VIEWER LABELS fork TIMEOUT 90)
